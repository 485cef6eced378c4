#include "engine/plan/explosion.h"

#include <algorithm>
#include <limits>

namespace dismantle {
namespace {

// Open interval of t where box + t·u overlaps o with positive volume; empty (lo ≥ hi) if never.
std::pair<double, double> overlapInterval(const Aabb& box, const Vec3& u, const Aabb& o) {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double l = o.lo[a] - box.hi[a], h = o.hi[a] - box.lo[a];  // need l < t·u < h
    if (u[a] == 0) {
      if (!(l < 0 && 0 < h)) return {0, 0};
      continue;
    }
    double t0 = l / u[a], t1 = h / u[a];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  return {lo, hi};
}

}  // namespace

double firstClearTravel(const Aabb& box, const Vec3& u, const std::vector<Aabb>& obstacles) {
  std::vector<std::pair<double, double>> iv;
  for (const Aabb& o : obstacles) {
    auto [lo, hi] = overlapInterval(box, u, o);
    if (lo < hi && hi > 0) iv.push_back({lo, hi});
  }
  std::sort(iv.begin(), iv.end());
  double t = 0;
  for (auto [lo, hi] : iv) {
    if (lo >= t) break;  // open intervals: t = lo is touching, clear
    t = std::max(t, hi);
  }
  return t;
}

ExplosionLayout layoutExplosion(const ExplosionInput& in, const ExplosionParams& params) {
  ExplosionLayout out;
  out.partOffset.assign(in.partCount, Vec3::Zero());
  const double gap = params.spacing * in.diameter;
  const Vec3 g = Vec3::Constant(gap);
  Aabb bb = in.bb0;
  std::map<int, const SequenceStep*> stepOf;
  for (const SequenceStep& s : in.plan->sequence) stepOf[s.partition] = &s;
  for (const auto& layer : in.plan->layers) {
    std::vector<Aabb> placed;
    Aabb grown = bb;
    // Placement order within a layer: removal order.
    std::vector<int> order = layer;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return std::make_pair(stepOf[a]->phase, a) < std::make_pair(stepOf[b]->phase, b);
    });
    for (int x : order) {
      const SequenceStep& s = *stepOf.at(x);
      const std::vector<Vec3> path = s.action.path(in.delta);
      Vec3 offset = Vec3::Zero();
      for (std::size_t k = 0; k + 1 < path.size(); ++k) offset += path[k];
      const Vec3 u = path.empty() ? Vec3::UnitZ() : path.back().normalized();
      // The partition as displayed so far: its parts moved by the partitions below it, which are
      // in lower layers and placed already (partOffset holds exactly their offsets).
      Aabb home;
      if (in.partBoxes.empty()) {
        home = in.boxes.at(x);
      } else {
        for (int q : in.parts.at(x)) home.extend(in.partBoxes[q].translated(out.partOffset[q]));
      }
      const Aabb box = home.translated(offset);
      std::vector<Aabb> obstacles{Aabb{bb.lo - g, bb.hi + g}};
      for (const Aabb& p : placed) obstacles.push_back({p.lo - g, p.hi + g});
      offset += firstClearTravel(box, u, obstacles) * u;
      out.partitionOffset[x] = offset;
      placed.push_back(home.translated(offset));
      grown.extend(placed.back());
      for (int q : in.parts.at(x)) out.partOffset[q] += offset;
    }
    bb = grown;
  }
  out.bounds = bb;
  return out;
}

}  // namespace dismantle
