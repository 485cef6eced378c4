// Batched blocking stage: prefilter → exact relations against fixed parts → dead samples/stops →
// the remaining relations on live work only, each phase as chunks of group pairs whose ray
// queries go to the RayCaster in one call. The decisions mirror engine/preprocess/cspace/
// blocking.cpp rule for rule (see blocking.h there); only the order of evaluation differs.
#include "gpu/blocking_batch.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <map>
#include <memory>

#include "engine/core/error.h"
#include "engine/preprocess/cspace/blocking_rules.h"
#include "engine/preprocess/cspace/group_meaning.h"
#include "engine/preprocess/cspace/start_overlap.h"

namespace dismantle::gpu {
namespace {

using namespace dismantle::cspace;

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Context {
  const Assembly& as;
  const StaticInfo& info;
  const std::vector<SampleRays>& rays;
  const OverlapShapes& overlap;  // the start check of the primaries, as the CPU reference does it
  int n, res2;

  void origin(const PairTask& t, double* o) const {
    const Vec3 ov = as.parts[t.a].offset - as.parts[t.b].offset;  // o = t_A − t_B (§3.3.5.1)
    o[0] = ov.x(), o[1] = ov.y(), o[2] = ov.z();
  }
  int primaryLast(const DeadInfo* dead, std::size_t k) const { return primaryLastStop(dead, k, n); }

  // The exact queries of one task, in a fixed order that decode() replays.
  void plan(const PairTask& t, const DeadInfo* dead, CastJob& job) const {
    const PartActions& acts = info.actions[t.a];
    double o[3];
    origin(t, o);
    for (std::size_t k = 0; k < acts.singular.size(); ++k) {
      const SampleMask live = t.sing[k] & ~(dead ? dead->sing[k] : 0);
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
      if (t.prim[k] && primaryLast(dead, k) >= 1) {
        FirstStopQuery q;
        for (int c = 0; c < 3; ++c) q.o[c] = o[c], q.p[c] = da.primary[c];
        q.lastStop = primaryLast(dead, k);
        job.firstStop.push_back(q);
      }
      for (int s = t.sec[k].first; s <= t.sec[k].second; ++s) {
        if (dead && dead->deadStop(static_cast<int>(k), s)) continue;
        AnyHitQuery q;
        for (int c = 0; c < 3; ++c) q.r.o[c] = o[c], q.r.p[c] = da.primary[c], q.d[c] = da.secondary[c];
        q.r.T = stopDistance(s, info.delta);
        job.anyHit.push_back(q);
      }
    }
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
      if (t.prim[k] && primaryLast(dead, k) >= 1)
        r.first[k] = start.firstBlockedStop(job.first[fi++], acts.dual[k].primary.data());
      for (int s = t.sec[k].first; s <= t.sec[k].second; ++s) {
        const bool hit = (dead && dead->deadStop(static_cast<int>(k), s)) ? true : job.hit[ai++] != 0;
        if (hit) appendStop(r.stops[k], s);
      }
    }
    return r;
  }

  bool hasLiveWork(const PairTask& t, const DeadInfo* dead) const { return cspace::hasLiveWork(t, dead, n); }
  PairResult deadOnly(const PairTask& t, const DeadInfo& dead) const { return cspace::deadOnly(info, t, dead); }
};

// Box prefilter for every ordered pair (§3.3.5.4); tasks sorted by (A, B).
std::vector<PairTask> prefilter(const Context& cx, const PartBoxes& boxes, TaskContext& ctx) {
  const int np = static_cast<int>(cx.as.parts.size());
  std::vector<std::vector<PairTask>> perA(np);
  std::atomic<bool> cancelled{false};
  tbb::parallel_for(0, np, [&](int a) {
    if (cx.info.fixed[a] || cancelled.load()) return;
    if (ctx.cancelled()) {
      cancelled = true;
      return;
    }
    for (int b = 0; b < np; ++b) {
      PairTask t;
      if (b != a && prefilterPair(cx.info, cx.rays, boxes, a, b, t)) perA[a].push_back(std::move(t));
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

// Evaluates the selected tasks; results[i] for tasks[i].
void evaluate(const Context& cx, const std::vector<MeshTopology>& topo, const std::vector<PairTask>& tasks,
              const std::vector<int>& selected, const std::vector<DeadInfo>* dead, RayCaster& caster,
              const BatchOptions& opt, std::vector<PairResult>& results, BatchStats& st, TaskContext& ctx,
              double progressBase, double progressSpan) {
  std::map<std::pair<int, int>, std::vector<int>> byGroups;
  for (int i : selected) {
    const PairTask& t = tasks[i];
    const DeadInfo* d = dead ? &(*dead)[t.a] : nullptr;
    if (!cx.hasLiveWork(t, d)) {
      results[i] = cx.deadOnly(t, *d);
      continue;
    }
    byGroups[{cx.as.parts[t.a].group, cx.as.parts[t.b].group}].push_back(i);
  }
  std::vector<std::pair<std::pair<int, int>, std::vector<int>>> groupJobs(byGroups.begin(), byGroups.end());
  // Chunk k's rays are cast (and decoded) on a second thread while chunk k + 1's C-space
  // obstacles are built here: the GPU answers one chunk while the CPU cores build the next, so
  // the stage takes about max(build, cast) per chunk instead of their sum. One cast at a time
  // (casters are not reentrant); each writes only its own tasks' results.
  struct CastOutcome {
    double seconds = 0;
  };
  // A std::async future joins in its destructor, so a throw while building (cancel, errors) still
  // waits for the cast that reads this frame.
  std::future<CastOutcome> inFlight;
  auto finishInFlight = [&] {
    if (!inFlight.valid()) return;
    const CastOutcome c = inFlight.get();  // rethrows the cast's error
    st.castSeconds += c.seconds;
    ++st.castCalls;
  };
  std::size_t next = 0;
  while (next < groupJobs.size()) {
    ctx.throwIfCancelled();
    // One chunk: consecutive group pairs within the candidate budget (at least one).
    std::size_t end = next;
    std::uint64_t budget = 0;
    while (end < groupJobs.size()) {
      const auto [ga, gb] = groupJobs[end].first;
      const std::uint64_t est = candidateEstimate(topo[ga], topo[gb]);
      if (end > next && budget + est > opt.candidateBudget) break;
      budget += est;
      ++end;
    }
    auto jobs = std::make_shared<std::vector<CastJob>>(end - next);
    const auto t0 = Clock::now();
    std::atomic<bool> cancelled{false};
    tbb::parallel_for(std::size_t{0}, jobs->size(), [&](std::size_t j) {
      if (cancelled.load() || ctx.cancelled()) {
        cancelled = true;
        return;
      }
      const auto& [groups, idx] = groupJobs[next + j];
      CastJob& job = (*jobs)[j];
      job.groupA = groups.first;
      job.groupB = groups.second;
      job.cs = CSpaceObject::build(topo[groups.first], topo[groups.second], /*cull=*/true);
      for (int i : idx) cx.plan(tasks[i], dead ? &(*dead)[tasks[i].a] : nullptr, job);
    });
    if (cancelled) throw Cancelled();
    st.buildSeconds += secondsSince(t0);
    for (const CastJob& job : *jobs) {
      st.primitives += job.cs.primitiveCount();
      st.anyHitQueries += job.anyHit.size();
      st.firstStopQueries += job.firstStop.size();
    }
    st.groupPairsBuilt += jobs->size();
    finishInFlight();  // the previous chunk, before the caster takes this one
    inFlight = std::async(std::launch::async, [&cx, &caster, &groupJobs, &tasks, &results, dead, jobs, first = next] {
      const auto t1 = Clock::now();
      caster.cast(*jobs, cx.info.delta);
      CastOutcome outcome{secondsSince(t1)};
      tbb::parallel_for(std::size_t{0}, jobs->size(), [&](std::size_t j) {
        const CastJob& job = (*jobs)[j];
        if (job.hit.size() != job.anyHit.size() || job.first.size() != job.firstStop.size())
          throw Error("internal error: ray caster " + caster.name() + " left queries unanswered");
        std::size_t ai = 0, fi = 0;
        for (int i : groupJobs[first + j].second)
          results[i] = cx.decode(tasks[i], dead ? &(*dead)[tasks[i].a] : nullptr, job, ai, fi);
      });
      return outcome;
    });
    next = end;
    ctx.progress(progressBase + progressSpan * static_cast<double>(next) / static_cast<double>(groupJobs.size()),
                 "blocking");
  }
  finishInFlight();
}

}  // namespace

void computeBlockingBatched(const Assembly& as, StaticInfo& info, TaskContext& ctx, RayCaster& caster,
                            const BatchOptions& opt, BatchStats* statsOut) {
  const auto tStart = Clock::now();
  const int np = static_cast<int>(as.parts.size());
  if (static_cast<int>(info.actions.size()) != np || static_cast<int>(info.fixed.size()) != np ||
      info.shrunkShapes.size() != as.groups.size())
    throw Error("internal error: blocking stage called before shrinking and prepareActions");
  const int res = info.params.res, n = info.params.stops;
  if (res < 1 || res > 7 || n < 1 || !(info.delta > 0)) throw Error("internal error: bad blocking parameters");
  BatchStats st;

  const std::vector<MeshTopology> topo = groupTopologies(as, info, ctx);
  caster.prepare(topo);

  const std::vector<SampleRays> rays = prepareSampleRays(info);  // SPEC §3.6, as the CPU reference
  const PartBoxes boxes = shrunkPartBoxes(as, info);

  const OverlapShapes overlap(topo);
  const Context cx{as, info, rays, overlap, n, res * res};
  ctx.progress(0.0, "blocking: prefilter");
  const auto tPre = Clock::now();
  std::vector<PairTask> tasks;
  const PrefilterInput pin{&as, &info, &rays, &boxes.boxes, boxes.pad};
  if (!caster.prefilter(pin, tasks, ctx)) tasks = prefilter(cx, boxes, ctx);
  st.prefilterSeconds = secondsSince(tPre);
  st.partPairs = tasks.size();
  std::vector<PairResult> results(tasks.size());

  // Exact relations against fixed parts first; what they block is dead for every other part.
  std::vector<int> fixedSel, otherSel;
  for (int i = 0; i < static_cast<int>(tasks.size()); ++i) (info.fixed[tasks[i].b] ? fixedSel : otherSel).push_back(i);
  evaluate(cx, topo, tasks, fixedSel, nullptr, caster, opt, results, st, ctx, 0.05, 0.15);
  std::vector<DeadInfo> dead(np);
  for (int a = 0; a < np; ++a)
    if (!info.fixed[a]) dead[a] = deadFromFixed(info.actions[a], n);
  for (int i : fixedSel) addFixedResult(dead[tasks[i].a], results[i]);
  evaluate(cx, topo, tasks, otherSel, &dead, caster, opt, results, st, ctx, 0.2, 0.8);

  // Sparse relations; tasks are sorted by (A, B), so blockers come out ascending.
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const PairTask& t = tasks[i];
    const PairResult& r = results[i];
    PartActions& acts = info.actions[t.a];
    for (std::size_t k = 0; k < acts.singular.size(); ++k)
      if (r.masks[k]) acts.singular[k].blockers.push_back({t.b, r.masks[k]});
    for (std::size_t k = 0; k < acts.dual.size(); ++k) {
      if (r.first[k] >= 1) acts.dual[k].primaryBlockers.push_back({t.b, r.first[k]});
      if (!r.stops[k].empty()) acts.dual[k].secondaryBlockers.push_back({t.b, r.stops[k]});
    }
  }
  ctx.progress(1.0, "blocking");
  st.totalSeconds = secondsSince(tStart);
  if (statsOut) *statsOut = st;
}

}  // namespace dismantle::gpu
