#include "engine/preprocess/cspace/blocking_rules.h"

#include <algorithm>
#include <cmath>

#include "engine/preprocess/cspace/box_cspace_impl.h"
#include "engine/preprocess/cspace/sample_directions_impl.h"

namespace dismantle::cspace {

std::vector<SampleRays> prepareSampleRays(StaticInfo& info) {
  const int res = info.params.res;
  const double h = std::tan(info.params.fovDeg * 3.14159265358979323846 / 360.0);
  std::vector<SampleRays> rays(info.actions.size());
  for (std::size_t a = 0; a < info.actions.size(); ++a) {
    for (SingularAction& sa : info.actions[a].singular) {
      sa.blockers.clear();
      std::vector<double> dirs(3 * static_cast<std::size_t>(res * res));
      double u[3], w[3];
      frustumBasis(sa.dir.data(), u, w);
      for (int j = 0; j < res; ++j)
        for (int i = 0; i < res; ++i) sampleDirection(sa.dir.data(), u, w, h, res, i, j, &dirs[3 * (j * res + i)]);
      rays[a].push_back(std::move(dirs));
    }
    for (DualAction& da : info.actions[a].dual) {
      da.primaryBlockers.clear();
      da.secondaryBlockers.clear();
    }
  }
  return rays;
}

PartBoxes shrunkPartBoxes(const Assembly& as, const StaticInfo& info) {
  PartBoxes out;
  out.boxes.resize(as.parts.size());
  double maxAbs = 0;
  std::vector<Aabb> groupBox(as.groups.size());
  for (std::size_t g = 0; g < as.groups.size(); ++g) groupBox[g] = info.shrunkShapes[g].bbox();
  for (std::size_t p = 0; p < as.parts.size(); ++p) {
    Aabb& b = out.boxes[p];
    b = groupBox[as.parts[p].group].translated(as.parts[p].offset);
    if (!b.empty()) maxAbs = std::max({maxAbs, b.lo.cwiseAbs().maxCoeff(), b.hi.cwiseAbs().maxCoeff()});
  }
  out.pad = 1e-9 * (info.diameter + maxAbs) + 1e-300;  // covers every rounding of the box arithmetic
  return out;
}

bool prefilterPair(const StaticInfo& info, const std::vector<SampleRays>& rays, const PartBoxes& boxes, int a, int b,
                   PairTask& t) {
  const int n = info.params.stops, res2 = info.params.res * info.params.res;
  const PartActions& acts = info.actions[a];
  const double zero[3] = {0, 0, 0};
  const Aabb &ba = boxes.boxes[a], &bb = boxes.boxes[b];
  const BoxC c = boxCSpace(ba.lo.data(), ba.hi.data(), bb.lo.data(), bb.hi.data(), boxes.pad);
  t.a = a;
  t.b = b;
  bool any = false;
  t.sing.assign(acts.singular.size(), 0);
  for (std::size_t k = 0; k < acts.singular.size(); ++k) {
    // the frustum's samples are tested one by one (cheap slab tests)
    for (int j = 0; j < res2; ++j)
      if (boxRayHits(c, zero, &rays[a][k][3 * j])) t.sing[k] |= SampleMask{1} << j;
    any = any || t.sing[k];
  }
  t.prim.assign(acts.dual.size(), 0);
  t.sec.assign(acts.dual.size(), {1, 0});
  for (std::size_t k = 0; k < acts.dual.size(); ++k) {
    const double* p = acts.dual[k].primary.data();
    const double* s = acts.dual[k].secondary.data();
    t.prim[k] = boxRayHits(c, zero, p) ? 1 : 0;
    int k0, k1;
    if (boxStopRange(c, p, s, info.delta, n, boxes.pad, k0, k1)) t.sec[k] = {k0, k1};
    any = any || t.prim[k] || t.sec[k].first <= t.sec[k].second;
  }
  return any;
}

DeadInfo deadFromFixed(const PartActions& acts, int n) {
  DeadInfo d;
  d.sing.assign(acts.singular.size(), 0);
  d.fFix.assign(acts.dual.size(), n);
  d.sec.assign(acts.dual.size(), std::vector<std::uint64_t>((n + 63) / 64, 0));
  return d;
}

void addFixedResult(DeadInfo& d, const PairResult& r) {
  for (std::size_t k = 0; k < r.masks.size(); ++k) d.sing[k] |= r.masks[k];
  for (std::size_t k = 0; k < r.first.size(); ++k) {
    if (r.first[k] >= 1) d.fFix[k] = std::min(d.fFix[k], r.first[k]);
    for (const StopRange& sr : r.stops[k])
      for (int q = sr.first; q <= sr.last; ++q) d.sec[k][q >> 6] |= std::uint64_t{1} << (q & 63);
  }
}

bool hasLiveWork(const PairTask& t, const DeadInfo* dead, int n) {
  if (!dead) return true;
  for (std::size_t k = 0; k < t.sing.size(); ++k)
    if (t.sing[k] & ~dead->sing[k]) return true;
  for (std::size_t k = 0; k < t.prim.size(); ++k) {
    if (t.prim[k] && primaryLastStop(dead, k, n) >= 1) return true;
    for (int q = t.sec[k].first; q <= t.sec[k].second; ++q)
      if (!dead->deadStop(static_cast<int>(k), q)) return true;
  }
  return false;
}

PairResult deadOnly(const StaticInfo& info, const PairTask& t, const DeadInfo& dead) {
  const PartActions& acts = info.actions[t.a];
  PairResult r;
  r.masks.assign(acts.singular.size(), 0);
  for (std::size_t k = 0; k < acts.singular.size(); ++k) r.masks[k] = t.sing[k] & dead.sing[k];
  r.first.assign(acts.dual.size(), -1);
  r.stops.assign(acts.dual.size(), {});
  for (std::size_t k = 0; k < acts.dual.size(); ++k)
    for (int q = t.sec[k].first; q <= t.sec[k].second; ++q) appendStop(r.stops[k], q);
  return r;
}

void appendStop(std::vector<StopRange>& r, int k) {
  if (!r.empty() && r.back().last == k - 1)
    r.back().last = k;
  else
    r.push_back({k, k});
}

}  // namespace dismantle::cspace
