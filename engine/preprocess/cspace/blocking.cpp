// Blocking relations with the polyhedral C-space (§3.3.5, §4.1.5): box prefilter per part pair and
// action (§3.3.5.4), exact fixed-part relations first, then the others on live samples/stops only
// (fixed-part occlusion, SPEC §3.8). Work goes to the RayCaster in batches of group pairs; the
// host builds batch k + 1 while batch k is answered (blocking.h).
#include "engine/preprocess/cspace/blocking.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "engine/core/error.h"
#include "engine/preprocess/cspace/blocking_rules.h"
#include "engine/preprocess/cspace/group_meaning.h"
#include "engine/preprocess/cspace/query_dedupe.h"
#include "engine/preprocess/cspace/query_region.h"
#include "engine/preprocess/cspace/start_overlap.h"
#include "engine/preprocess/memory_limit.h"
#include "engine/preprocess/stages.h"

namespace dismantle::cspace {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::uint64_t popcount(SampleMask m) { return static_cast<std::uint64_t>(__builtin_popcountll(m)); }

// How a pair's queries are written down and its answers read back.
struct Queries {
  const Assembly& as;
  const StaticInfo& info;
  const std::vector<SampleRays>& rays;
  const OverlapShapes& overlap;  // the start check of the primaries (start_overlap.h)
  int n, res2;

  void origin(const PairTask& t, double* o) const {
    const Vec3 ov = as.parts[t.a].offset - as.parts[t.b].offset;  // o = t_A − t_B (§3.3.5.1)
    o[0] = ov.x(), o[1] = ov.y(), o[2] = ov.z();
  }

  // The exact queries of one task, in a fixed order that decode() replays; returns how many
  // samples and stops are dead (filled conservatively instead of cast).
  std::uint64_t plan(const PairTask& t, const DeadInfo* dead, CastJob& job) const {
    const PartActions& acts = info.actions[t.a];
    double o[3];
    origin(t, o);
    std::uint64_t deadCount = 0;
    for (std::size_t k = 0; k < acts.singular.size(); ++k) {
      const SampleMask d = dead ? dead->sing[k] : 0;
      deadCount += popcount(t.sing[k] & d);
      const SampleMask live = t.sing[k] & ~d;
      for (int j = 0; j < res2; ++j) {
        if (!((live >> j) & 1)) continue;
        AnyHitQuery q;
        for (int c = 0; c < 3; ++c) q.r.o[c] = o[c], q.r.p[c] = 0, q.d[c] = rays[t.a][k][3 * j + c];
        q.r.T = 0;
        job.anyHit.push_back(q);
      }
    }
    for (std::size_t k = 0; k < acts.dual.size(); ++k) {
      const DualAction& da = acts.dual[k];
      const int last = primaryLastStop(dead, k, n);
      if (t.prim[k] && last >= 1) {
        FirstStopQuery q;
        for (int c = 0; c < 3; ++c) q.o[c] = o[c], q.p[c] = da.primary[c];
        q.lastStop = last;
        job.firstStop.push_back(q);
      }
      for (int s = t.sec[k].first; s <= t.sec[k].second; ++s) {
        if (dead && dead->deadStop(static_cast<int>(k), s)) {
          ++deadCount;
          continue;
        }
        AnyHitQuery q;
        for (int c = 0; c < 3; ++c) q.r.o[c] = o[c], q.r.p[c] = da.primary[c], q.d[c] = da.secondary[c];
        q.r.T = stopDistance(s, info.delta);
        job.anyHit.push_back(q);
      }
    }
    return deadCount;
  }

  // Consumes this task's answers (from positions ai / fi) in plan() order. Exact where live,
  // conservative (box candidate) where dead.
  PairResult decode(const PairTask& t, const DeadInfo* dead, const CastJob& job, std::size_t& ai,
                    std::size_t& fi) const {
    const PartActions& acts = info.actions[t.a];
    PairResult r;
    r.masks.assign(acts.singular.size(), 0);
    for (std::size_t k = 0; k < acts.singular.size(); ++k) {
      const SampleMask d = dead ? dead->sing[k] : 0;
      const SampleMask live = t.sing[k] & ~d;
      SampleMask m = t.sing[k] & d;
      for (int j = 0; j < res2; ++j)
        if ((live >> j) & 1)
          if (job.hit[ai++]) m |= SampleMask{1} << j;
      r.masks[k] = m;
    }
    r.first.assign(acts.dual.size(), -1);
    r.stops.assign(acts.dual.size(), {});
    double o[3];
    origin(t, o);
    PrimaryStartCheck start(overlap, as.parts[t.a].group, as.parts[t.b].group, o, info.delta);
    for (std::size_t k = 0; k < acts.dual.size(); ++k) {
      if (t.prim[k] && primaryLastStop(dead, k, n) >= 1)
        r.first[k] = start.firstBlockedStop(job.first[fi++], acts.dual[k].primary.data());
      for (int s = t.sec[k].first; s <= t.sec[k].second; ++s) {
        const bool hit = (dead && dead->deadStop(static_cast<int>(k), s)) ? true : job.hit[ai++] != 0;
        if (hit) appendStop(r.stops[k], s);
      }
    }
    return r;
  }
};

// The relations found so far, per moving part, in the order they arrive; sorted by blocker at the
// end. A pair's result goes in as soon as it is known, so no pair's result is kept.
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

// Box prefilter for every ordered pair (§3.3.5.4); tasks sorted by (A, B).
std::vector<PairTask> prefilter(const StaticInfo& info, const std::vector<SampleRays>& rays, const PartBoxes& boxes,
                                TaskContext& ctx) {
  const int np = static_cast<int>(info.actions.size());
  std::vector<std::vector<PairTask>> perA(np);
  std::atomic<bool> cancelled{false};
  tbb::parallel_for(0, np, [&](int a) {
    if (info.fixed[a] || cancelled.load()) return;
    if (ctx.cancelled()) {
      cancelled = true;
      return;
    }
    for (int b = 0; b < np; ++b) {
      PairTask t;
      if (b != a && prefilterPair(info, rays, boxes, a, b, t)) perA[a].push_back(std::move(t));
    }
  });
  if (cancelled) throw Cancelled();
  std::vector<PairTask> all;
  for (auto& v : perA)
    for (auto& t : v) all.push_back(std::move(t));
  return all;
}

// Upper bound of the candidate primitives of C(A, B) (face–vertex both ways, two per edge pair).
std::uint64_t candidateEstimate(const MeshTopology& a, const MeshTopology& b) {
  return std::uint64_t(b.triangles.size()) * a.vertexCount() + std::uint64_t(a.triangles.size()) * b.vertexCount() +
         2 * std::uint64_t(a.edges.size()) * b.edges.size();
}

// The part of C(A, B) the job's queries can reach, when the obstacle is large enough for the
// region to pay (BlockingOptions::pruneFromCandidates) and the region leaves enough out.
std::optional<QueryRegion> regionOf(const CastJob& job, const MeshTopology& a, const MeshTopology& b, double delta,
                                    const BlockingOptions& opt, bool hostSums) {
  const std::uint64_t candidates = candidateEstimate(a, b);
  if (candidates < opt.pruneFromCandidates || a.vertexCount() == 0 || b.vertexCount() == 0) return std::nullopt;
  double aLo[3], aHi[3], bLo[3], bHi[3], lo[3], hi[3];  // the obstacle's box: b − a over both vertex sets
  a.bounds(aLo, aHi);
  b.bounds(bLo, bHi);
  for (int c = 0; c < 3; ++c) {
    lo[c] = bLo[c] - aHi[c];
    hi[c] = bHi[c] - aLo[c];
  }
  // Finer grids for larger obstacles: 16³ cells from 64K candidates, 32³ from 1M, 64³ from 16M.
  const int cells = candidates >= (16u << 20) ? 64 : candidates >= (1u << 20) ? 32 : 16;
  std::optional<QueryRegion> r = QueryRegion::of(job.anyHit, job.firstStop, delta, lo, hi, cells, hostSums);
  if (r && r->reachedFraction() > 0.6) return std::nullopt;  // the checks would cost more than they save
  return r;
}

struct Stage {
  const Queries& q;
  const std::vector<MeshTopology>& topo;
  const std::vector<PairTask>& tasks;
  RayCaster& caster;
  const BlockingOptions& opt;
  TaskContext& ctx;
  BlockingStats& st;
};

// Evaluates the selected tasks; onResult(task, result) gets each pair's result, from any thread,
// in any order, as soon as it is known. Progress runs from base to base + span.
template <class OnResult>
void evaluate(const Stage& sg, const std::vector<int>& selected, const std::vector<DeadInfo>* dead, double base,
              double span, OnResult&& onResult) {
  const Queries& q = sg.q;
  std::map<std::pair<int, int>, std::vector<int>> byGroups;
  for (int i : selected) {
    const PairTask& t = sg.tasks[i];
    const DeadInfo* d = dead ? &(*dead)[t.a] : nullptr;
    if (hasLiveWork(t, d, q.n)) {
      byGroups[{q.as.parts[t.a].group, q.as.parts[t.b].group}].push_back(i);
      continue;
    }
    const PairResult r = deadOnly(q.info, t, *d);  // no live query: no C-space needed
    for (const SampleMask m : r.masks) sg.st.deadSkipped += popcount(m);
    for (const auto& stops : r.stops)
      for (const StopRange& sr : stops) sg.st.deadSkipped += static_cast<std::uint64_t>(sr.last - sr.first + 1);
    onResult(t, r);
  }
  const std::vector<std::pair<std::pair<int, int>, std::vector<int>>> groupJobs(byGroups.begin(), byGroups.end());
  const std::uint64_t budget = sg.opt.candidateBudget ? sg.opt.candidateBudget : sg.caster.candidateBudget();
  // Progress: half a unit when a group pair's obstacle is built, half when its answers are in.
  std::atomic<std::size_t> units{0};
  std::mutex progressMutex;
  auto advance = [&](std::size_t u) {
    const std::size_t done = units += u;
    std::lock_guard lock(progressMutex);
    sg.ctx.progress(base + span * static_cast<double>(done) / static_cast<double>(2 * groupJobs.size()), "blocking");
  };
  // Batch k's rays are cast (and decoded) on a second thread while batch k + 1's obstacles are
  // built here: a GPU answers one batch while the CPU cores build the next. One cast at a time
  // (casters are not reentrant); each decodes only its own tasks. A std::async future joins in
  // its destructor, so a throw while building (cancel, errors) still waits for the cast that
  // reads this frame.
  std::future<double> inFlight;
  auto finishInFlight = [&] {
    if (!inFlight.valid()) return;
    sg.st.castSeconds += inFlight.get();  // rethrows the cast's error
    ++sg.st.castCalls;
  };
  std::size_t next = 0;
  while (next < groupJobs.size()) {
    sg.ctx.throwIfCancelled();
    // One batch: consecutive group pairs within the candidate budget (at least one).
    std::size_t end = next;
    std::uint64_t used = 0;
    while (end < groupJobs.size()) {
      const auto [ga, gb] = groupJobs[end].first;
      const std::uint64_t est = candidateEstimate(sg.topo[ga], sg.topo[gb]);
      if (end > next && used + est > budget) break;
      used += est;
      ++end;
    }
    // Bounded memory (memory_limit.h): this batch's obstacles charge what they keep against the
    // limit less what is resident now (the batch in flight included).
    const std::uint64_t resident = residentBytes(), limit = memoryLimit();
    if (resident >= limit) throw obstacleMemoryError(q.as, groupJobs[next].first.first, groupJobs[next].first.second, 0);
    ObstacleAllowance allowance(limit - resident);
    auto jobs = std::make_shared<std::vector<CastJob>>(end - next);
    auto copies = std::make_shared<std::vector<QueryCopies>>(jobs->size());
    std::vector<CullStats> cull(jobs->size());
    std::vector<std::uint64_t> deadCount(jobs->size(), 0), regions(jobs->size(), 0);
    std::vector<double> reachedSum(jobs->size(), 0);
    const auto t0 = Clock::now();
    std::atomic<bool> cancelled{false};
    // Polled before each group pair: its C-space build is the stage's longest uninterrupted work.
    tbb::parallel_for(std::size_t{0}, jobs->size(), [&](std::size_t j) {
      if (cancelled.load() || sg.ctx.cancelled()) {
        cancelled = true;
        return;
      }
      const auto& [groups, idx] = groupJobs[next + j];
      CastJob& job = (*jobs)[j];
      job.groupA = groups.first;
      job.groupB = groups.second;
      for (int i : idx) deadCount[j] += q.plan(sg.tasks[i], dead ? &(*dead)[sg.tasks[i].a] : nullptr, job);
      (*copies)[j] = dropDuplicateQueries(job);  // copies of a query are cast once (query_dedupe.h)
      const MeshTopology& ta = sg.topo[groups.first];
      const MeshTopology& tb = sg.topo[groups.second];
      // A caster that builds the obstacles computes the prefix sums itself (on the device).
      std::optional<QueryRegion> region = regionOf(job, ta, tb, q.info.delta, sg.opt, !sg.caster.buildsObstacles());
      if (region) {
        ++regions[j];
        reachedSum[j] = region->reachedFraction();
      }
      if (sg.caster.buildsObstacles()) {  // the caster builds C(A, B) for these queries itself
        job.cull = sg.opt.cull;
        if (region) job.region = std::make_shared<const QueryRegion>(std::move(*region));
      } else {
        try {
          job.cs = CSpaceObject::build(ta, tb, sg.opt.cull, &cull[j], true, region ? &*region : nullptr, &allowance);
        } catch (const ObstacleAllowanceExceeded& e) {
          throw obstacleMemoryError(q.as, groups.first, groups.second, e.kept);
        }
        job.primitives = job.cs.primitiveCount();
      }
      advance(1);
    });
    if (cancelled) throw Cancelled();
    sg.st.buildSeconds += secondsSince(t0);
    for (std::size_t j = 0; j < jobs->size(); ++j) {
      const CastJob& job = (*jobs)[j];
      sg.st.cull += cull[j];
      sg.st.anyHitQueries += job.anyHit.size();
      sg.st.firstStopQueries += job.firstStop.size();
      sg.st.deadSkipped += deadCount[j];
      sg.st.duplicateQueries += (*copies)[j].dropped;
      sg.st.regions += regions[j];
      sg.st.regionReachedSum += reachedSum[j];
    }
    sg.st.groupPairsBuilt += jobs->size();
    finishInFlight();  // the previous batch, before the caster takes this one
    inFlight = std::async(std::launch::async, [&sg, &q, &groupJobs, &onResult, &advance, dead, jobs, copies,
                                               first = next] {
      const auto t1 = Clock::now();
      sg.caster.cast(*jobs, q.info.delta, sg.ctx);
      const double seconds = secondsSince(t1);
      for (const CastJob& job : *jobs) sg.st.primitives += job.primitives;  // known once built
      tbb::parallel_for(std::size_t{0}, jobs->size(), [&](std::size_t j) {
        CastJob& job = (*jobs)[j];
        if (job.hit.size() != job.anyHit.size() || job.first.size() != job.firstStop.size())
          throw Error("internal error: ray caster " + sg.caster.name() + " left queries unanswered");
        restoreAnswers(job, (*copies)[j]);
        std::size_t ai = 0, fi = 0;
        for (int i : groupJobs[first + j].second) {
          const PairTask& t = sg.tasks[i];
          onResult(t, q.decode(t, dead ? &(*dead)[t.a] : nullptr, job, ai, fi));
        }
      });
      advance(jobs->size());
      return seconds;
    });
    next = end;
  }
  finishInFlight();
}

}  // namespace

void computeBlocking(const Assembly& as, StaticInfo& info, TaskContext& ctx, const BlockingOptions& opt,
                     RayCaster& caster, BlockingStats* statsOut) {
  const auto tStart = Clock::now();
  const int np = static_cast<int>(as.parts.size());
  if (static_cast<int>(info.actions.size()) != np || static_cast<int>(info.fixed.size()) != np ||
      info.shrunkShapes.size() != as.groups.size())
    throw Error("internal error: blocking stage called before shrinking and prepareActions");
  const int res = info.params.res, n = info.params.stops;
  if (res < 1 || res > 7 || n < 1 || !(info.delta > 0)) throw Error("internal error: bad blocking parameters");
  BlockingStats st;

  // Per group: topology of the shrunk representative (rules 1–3 need it once per group).
  const std::vector<MeshTopology> topo = groupTopologies(as, info, ctx);
  caster.prepare(topo);
  const std::vector<SampleRays> rays = prepareSampleRays(info);  // SPEC §3.6
  const PartBoxes boxes = shrunkPartBoxes(as, info);
  const OverlapShapes overlap(topo);
  const Queries q{as, info, rays, overlap, n, res * res};

  ctx.progress(0.0, "blocking: prefilter");
  const auto tPre = Clock::now();
  std::vector<PairTask> tasks;
  const PrefilterInput pin{&as, &info, &rays, &boxes.boxes, boxes.pad};
  if (!caster.prefilter(pin, tasks, ctx)) tasks = prefilter(info, rays, boxes, ctx);
  st.prefilterSeconds = secondsSince(tPre);
  st.partPairs = tasks.size();

  const Stage sg{q, topo, tasks, caster, opt, ctx, st};
  Collector out(info);
  std::vector<int> fixedSel, otherSel;
  for (int i = 0; i < static_cast<int>(tasks.size()); ++i)
    (opt.occlusion && info.fixed[tasks[i].b] ? fixedSel : otherSel).push_back(i);
  std::vector<DeadInfo> dead;
  if (opt.occlusion) {
    // Fixed blockers first, exactly: what they block is dead for the others (SPEC §3.8).
    dead.resize(np);
    for (int a = 0; a < np; ++a)
      if (!info.fixed[a]) dead[a] = deadFromFixed(info.actions[a], n);
    std::vector<std::mutex> deadLocks(np);
    evaluate(sg, fixedSel, nullptr, 0.05, 0.15, [&](const PairTask& t, const PairResult& r) {
      {
        std::lock_guard lock(deadLocks[t.a]);
        addFixedResult(dead[t.a], r);
      }
      out.add(t.a, t.b, r);
    });
  }
  evaluate(sg, otherSel, opt.occlusion ? &dead : nullptr, 0.2, 0.8,
           [&](const PairTask& t, const PairResult& r) { out.add(t.a, t.b, r); });
  out.finish(info);
  st.raysCast = st.anyHitQueries + st.firstStopQueries;
  st.totalSeconds = secondsSince(tStart);
  ctx.progress(1.0, "blocking");
  if (statsOut) *statsOut = st;
}

void computeBlocking(const Assembly& as, StaticInfo& info, TaskContext& ctx, const BlockingOptions& opt,
                     BlockingStats* stats) {
  CpuRayCaster caster;
  computeBlocking(as, info, ctx, opt, caster, stats);
}

}  // namespace dismantle::cspace

namespace dismantle {
void computeBlockingCpu(const Assembly& as, StaticInfo& info, TaskContext& ctx) {
  cspace::computeBlocking(as, info, ctx, cspace::BlockingOptions{});
}
}  // namespace dismantle
