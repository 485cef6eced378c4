// Blocking relations with the polyhedral C-space (§3.3.5, §4.1.5): box prefilter per part pair and
// action (§3.3.5.4), exact fixed-part relations first, then the others on live samples/stops only
// (fixed-part occlusion, SPEC §3.8). One C-space object per group pair, built in a TBB task,
// evaluated for all its part pairs and dropped; each pair's prefilter and result live only while
// it is evaluated, so memory is the C-spaces of the running jobs plus the relations themselves.
#include "engine/preprocess/cspace/blocking.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

#include "engine/core/error.h"
#include "engine/preprocess/cspace/blocking_rules.h"
#include "engine/preprocess/cspace/group_meaning.h"
#include "engine/preprocess/cspace/start_overlap.h"
#include "engine/preprocess/stages.h"

namespace dismantle::cspace {
namespace {


class Evaluator {
 public:
  Evaluator(const Assembly& as, const StaticInfo& info, const std::vector<SampleRays>& rays, const OverlapShapes& overlap)
      : as_(as), info_(info), rays_(rays), overlap_(overlap), n_(info.params.stops) {}

  // Exact where live, conservative (box candidate) where dead.
  PairResult evaluate(const CSpaceObject& cs, const PairTask& t, const DeadInfo* dead, BlockingStats& st) const {
    const PartActions& acts = info_.actions[t.a];
    const Vec3 ov = as_.parts[t.a].offset - as_.parts[t.b].offset;  // o = t_A − t_B (§3.3.5.1)
    const double o[3] = {ov.x(), ov.y(), ov.z()};
    PairResult r;
    r.masks.assign(acts.singular.size(), 0);
    for (std::size_t k = 0; k < acts.singular.size(); ++k) {
      const SampleMask cand = t.sing[k];
      if (!cand) continue;
      const SampleMask d = dead ? dead->sing[k] : 0;
      SampleMask m = cand & d;
      st.deadSkipped += static_cast<std::uint64_t>(__builtin_popcountll(cand & d));
      const SampleMask live = cand & ~d;
      st.raysCast += static_cast<std::uint64_t>(__builtin_popcountll(live));
      m |= cs.sampleHits(o, rays_[t.a][k].data(), live);
      r.masks[k] = m;
    }
    r.first.assign(acts.dual.size(), -1);
    r.stops.assign(acts.dual.size(), {});
    PrimaryStartCheck start(overlap_, as_.parts[t.a].group, as_.parts[t.b].group, o, info_.delta);
    for (std::size_t k = 0; k < acts.dual.size(); ++k) {
      const DualAction& da = acts.dual[k];
      const double p[3] = {da.primary.x(), da.primary.y(), da.primary.z()};
      const double s[3] = {da.secondary.x(), da.secondary.y(), da.secondary.z()};
      if (t.prim[k]) {
        const int last = primaryLastStop(dead, k, n_);
        if (last >= 1) {
          ++st.raysCast;
          r.first[k] = start.firstBlockedStop(cs.firstBlockedStop(o, p, info_.delta, last), p);
        }
      }
      const auto [k0, k1] = t.sec[k];
      for (int q = k0; q <= k1; ++q) {
        bool hit;
        if (dead && dead->deadStop(static_cast<int>(k), q)) {
          hit = true;  // conservative: q is a box candidate
          ++st.deadSkipped;
        } else {
          ++st.raysCast;
          RayOrigin ro;
          for (int c = 0; c < 3; ++c) ro.o[c] = o[c], ro.p[c] = p[c];
          ro.T = stopDistance(q, info_.delta);
          hit = cs.anyHit(ro, s);
        }
        if (hit) appendStop(r.stops[k], q);
      }
    }
    return r;
  }

  // Only the conservative part (when a pair has no live work, no C-space is built).
  PairResult deadOnly(const PairTask& t, const DeadInfo& dead, BlockingStats& st) const {
    PairResult r = cspace::deadOnly(info_, t, dead);
    for (std::size_t k = 0; k < r.masks.size(); ++k)
      st.deadSkipped += static_cast<std::uint64_t>(__builtin_popcountll(r.masks[k]));
    for (const auto& stops : r.stops)
      for (const StopRange& sr : stops) st.deadSkipped += static_cast<std::uint64_t>(sr.last - sr.first + 1);
    return r;
  }

  bool hasLiveWork(const PairTask& t, const DeadInfo* dead) const { return cspace::hasLiveWork(t, dead, n_); }

 private:
  const Assembly& as_;
  const StaticInfo& info_;
  const std::vector<SampleRays>& rays_;
  const OverlapShapes& overlap_;
  int n_;
};

// The relations found so far, per moving part, in the order they arrive; sorted by blocker at the
// end. A pair's result goes in as soon as it is known, so no pair's task or result is kept.
class Collector {
 public:
  explicit Collector(const StaticInfo& info) : locks_(info.actions.size()), acts_(info.actions.size()) {
    for (std::size_t a = 0; a < info.actions.size(); ++a) {
      acts_[a].singular.resize(info.actions[a].singular.size());
      acts_[a].dual.resize(info.actions[a].dual.size());
    }
  }
  void add(int a, int b, const PairResult& r) {
    std::lock_guard lock(locks_[a]);
    PartActions& acts = acts_[a];
    for (std::size_t k = 0; k < acts.singular.size(); ++k)
      if (r.masks[k]) acts.singular[k].blockers.push_back({b, r.masks[k]});
    for (std::size_t k = 0; k < acts.dual.size(); ++k) {
      if (r.first[k] >= 1) acts.dual[k].primaryBlockers.push_back({b, r.first[k]});
      if (!r.stops[k].empty()) acts.dual[k].secondaryBlockers.push_back({b, r.stops[k]});
    }
  }
  // Moves the relations into info, blockers ascending.
  void finish(StaticInfo& info) {
    auto byPart = [](const auto& x, const auto& y) { return x.part < y.part; };
    for (std::size_t a = 0; a < acts_.size(); ++a) {
      for (std::size_t k = 0; k < acts_[a].singular.size(); ++k) {
        auto& v = info.actions[a].singular[k].blockers;
        v = std::move(acts_[a].singular[k].blockers);
        std::sort(v.begin(), v.end(), byPart);
      }
      for (std::size_t k = 0; k < acts_[a].dual.size(); ++k) {
        auto& p = info.actions[a].dual[k].primaryBlockers;
        p = std::move(acts_[a].dual[k].primaryBlockers);
        std::sort(p.begin(), p.end(), byPart);
        auto& s = info.actions[a].dual[k].secondaryBlockers;
        s = std::move(acts_[a].dual[k].secondaryBlockers);
        std::sort(s.begin(), s.end(), byPart);
      }
    }
  }

 private:
  std::vector<std::mutex> locks_;
  std::vector<PartActions> acts_;
};

struct PassInput {
  const Assembly& as;
  const StaticInfo& info;
  const std::vector<MeshTopology>& topo;
  const std::vector<SampleRays>& rays;
  const PartBoxes& boxes;
  const Evaluator& ev;
  const BlockingOptions& opt;
};

// One pass over the ordered pairs (A, B) with A movable and wantB(B): per group pair, the box
// prefilter of each part pair, then — only if some pair has live work — one C-space shared by
// all of them (built in the job, dropped at its end; at most one per running job). onResult gets
// every pair's result (in parallel, any order).
template <class WantB, class OnResult>
void runPass(const PassInput& in, WantB&& wantB, const std::vector<DeadInfo>* dead, BlockingStats& stats,
             TaskContext& ctx, double progressBase, double progressSpan, OnResult&& onResult) {
  const int ng = static_cast<int>(in.as.groups.size());
  std::vector<std::vector<int>> movers(ng), blockers(ng);
  for (int p = 0; p < static_cast<int>(in.as.parts.size()); ++p) {
    if (!in.info.fixed[p]) movers[in.as.parts[p].group].push_back(p);
    if (wantB(p)) blockers[in.as.parts[p].group].push_back(p);
  }
  std::vector<std::pair<int, int>> jobs;
  for (int ga = 0; ga < ng; ++ga)
    for (int gb = 0; gb < ng; ++gb)
      if (!movers[ga].empty() && !blockers[gb].empty()) jobs.emplace_back(ga, gb);
  std::atomic<bool> cancelled{false};
  std::atomic<std::size_t> done{0};
  std::mutex statsMutex, progressMutex;
  tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t j) {
    // Polled before each group pair: its C-space build is the stage's longest uninterrupted work.
    if (cancelled.load() || ctx.cancelled()) {
      cancelled = true;
      return;
    }
    const auto [ga, gb] = jobs[j];
    const std::vector<int>& movA = movers[ga];
    const std::vector<int>& blkB = blockers[gb];
    // Does any pair need the exact C-space? (stops at the first that does)
    bool need = false;
    {
      PairTask t;
      for (std::size_t i = 0; i < movA.size() && !need; ++i)
        for (int b : blkB)
          if (b != movA[i] && prefilterPair(in.info, in.rays, in.boxes, movA[i], b, t) &&
              in.ev.hasLiveWork(t, dead ? &(*dead)[movA[i]] : nullptr)) {
            need = true;
            break;
          }
    }
    BlockingStats local;
    CSpaceObject cs;
    if (need) {
      cs = CSpaceObject::build(in.topo[ga], in.topo[gb], in.opt.cull, &local.cull);
      ++local.groupPairsBuilt;
    }
    std::mutex localMutex;
    tbb::parallel_for(std::size_t{0}, movA.size(), [&](std::size_t i) {
      if (cancelled.load()) return;
      if (ctx.cancelled()) {
        cancelled = true;
        return;
      }
      const int a = movA[i];
      const DeadInfo* d = dead ? &(*dead)[a] : nullptr;
      BlockingStats mine;
      PairTask t;
      for (int b : blkB) {
        if (cancelled.load()) return;
        if (b == a || !prefilterPair(in.info, in.rays, in.boxes, a, b, t)) continue;
        ++mine.partPairs;
        const PairResult r = in.ev.hasLiveWork(t, d) ? in.ev.evaluate(cs, t, d, mine) : in.ev.deadOnly(t, *d, mine);
        onResult(t, r);
      }
      std::lock_guard lock(localMutex);
      local.partPairs += mine.partPairs;
      local.raysCast += mine.raysCast;
      local.deadSkipped += mine.deadSkipped;
    });
    {
      std::lock_guard lock(statsMutex);
      stats.cull += local.cull;
      stats.groupPairsBuilt += local.groupPairsBuilt;
      stats.partPairs += local.partPairs;
      stats.raysCast += local.raysCast;
      stats.deadSkipped += local.deadSkipped;
    }
    const std::size_t nd = ++done;
    std::lock_guard lock(progressMutex);
    ctx.progress(progressBase + progressSpan * static_cast<double>(nd) / static_cast<double>(jobs.size()), "blocking");
  });
  if (cancelled) throw Cancelled();
}

}  // namespace

void computeBlocking(const Assembly& as, StaticInfo& info, TaskContext& ctx, const BlockingOptions& opt,
                     BlockingStats* statsOut) {
  const int np = static_cast<int>(as.parts.size());
  if (static_cast<int>(info.actions.size()) != np || static_cast<int>(info.fixed.size()) != np ||
      info.shrunkShapes.size() != as.groups.size())
    throw Error("internal error: blocking stage called before shrinking and prepareActions");
  const int res = info.params.res, n = info.params.stops;
  if (res < 1 || res > 7 || n < 1 || !(info.delta > 0)) throw Error("internal error: bad blocking parameters");
  BlockingStats stats;

  // Per group: topology of the shrunk representative (rules 1–3 need it once per group).
  const std::vector<MeshTopology> topo = groupTopologies(as, info, ctx);

  const std::vector<SampleRays> rays = prepareSampleRays(info);  // SPEC §3.6
  const PartBoxes boxes = shrunkPartBoxes(as, info);

  ctx.progress(0.0, "blocking");
  const OverlapShapes overlap(topo);
  const Evaluator ev(as, info, rays, overlap);
  const PassInput in{as, info, topo, rays, boxes, ev, opt};
  Collector out(info);
  std::vector<DeadInfo> dead;
  if (opt.occlusion) {
    // Fixed blockers first, exactly: what they block is dead for the others (SPEC §3.8).
    dead.resize(np);
    for (int a = 0; a < np; ++a)
      if (!info.fixed[a]) dead[a] = deadFromFixed(info.actions[a], n);
    std::vector<std::mutex> deadLocks(np);
    runPass(
        in, [&](int b) { return static_cast<bool>(info.fixed[b]); }, nullptr, stats, ctx, 0.0, 0.2,
        [&](const PairTask& t, const PairResult& r) {
          {
            std::lock_guard lock(deadLocks[t.a]);
            addFixedResult(dead[t.a], r);
          }
          out.add(t.a, t.b, r);
        });
  }
  runPass(
      in, [&](int b) { return !(opt.occlusion && info.fixed[b]); }, opt.occlusion ? &dead : nullptr, stats, ctx, 0.2,
      0.8, [&](const PairTask& t, const PairResult& r) { out.add(t.a, t.b, r); });
  out.finish(info);
  ctx.progress(1.0, "blocking");
  if (statsOut) *statsOut = stats;
}

}  // namespace dismantle::cspace

namespace dismantle {
void computeBlockingCpu(const Assembly& as, StaticInfo& info, TaskContext& ctx) {
  cspace::computeBlocking(as, info, ctx, cspace::BlockingOptions{});
}
}  // namespace dismantle
