#pragma once
// Blocking relations of every prepared removal action (SPEC §3.5–3.8, thesis §3.3.5, §4.1.5):
// the C-space method with an AABB prefilter and fixed-part occlusion. computeBlockingCpu
// (stages.h) is computeBlocking with the default options.
//
// What is evaluated exactly, and what is omitted (the planner relies on this):
//  * Blockers that are fixed parts: every mask bit, every primary index and every secondary
//    stop is exact.
//  * A singular sample k of part A is DEAD when a fixed part's mask has bit k. A dual stop k is
//    DEAD when k >= fFix (fFix = smallest first-blocked stop of a fixed primary blocker) or a
//    fixed part is in stop k's secondary set. Dead samples and stops are blocked for good
//    (SPEC §3.8), so for non-fixed blockers they are not evaluated; instead they are filled
//    CONSERVATIVELY: bit/stop set iff the sample ray (stop's secondary ray) meets the bounding-box
//    C-space (boxRayHits / boxStopRange in box_cspace_impl.h). So a stored relation is never
//    "free" where the exact answer is "blocked"; on dead samples/stops it may say "blocked" where
//    the exact answer is "free".
//  * Live samples and stops of non-fixed blockers are exact.
//  * A primary that starts in contact with B heading into it, or with A already overlapping B
//    (SPEC §3.6's meaning of overlap), has first blocked stop 1 (start_overlap.h): the walk alone
//    would answer the stop where the segment leaves C.
//  * Primary blockers: a non-fixed part B is listed iff its exact first blocked stop f_B < fFix
//    (and f_B <= n − 1); a B with f_B >= fFix could never lower the minimum and is omitted.
//    Any part (fixed or not) whose first contact lies beyond the last stop n − 1 is not listed.
//  * With options.occlusion = false everything is exact (used by the tests as the reference).
//
// One orchestration for every backend (issue 11): box prefilter → exact relations against fixed
// parts → dead samples/stops → the remaining relations on live work only. Each phase runs in
// batches of group pairs: the host builds a batch's C-space obstacles (CSpaceObject::build) and
// the exact queries on them, a RayCaster (ray_caster.h) answers them while the host builds the
// next batch, and every answer is decoded and stored at once. Memory: the tasks of the box
// prefilter, two batches of obstacles (each within the caster's candidate budget, at least one
// group pair) and the relations themselves. The CPU backend is computeBlocking with CpuRayCaster;
// the CUDA backend the same call with gpu::CudaRayCaster.
#include <cstdint>

#include "engine/assembly/assembly.h"
#include "engine/core/task.h"
#include "engine/preprocess/cspace/cspace_object.h"
#include "engine/preprocess/cspace/ray_caster.h"
#include "engine/preprocess/static_info.h"

namespace dismantle::cspace {

struct BlockingOptions {
  bool cull = true;       // Li & McMains rules (false keeps every candidate primitive)
  bool occlusion = true;  // fixed-part occlusion (false: all relations exact)
  // Candidate primitives (before culling) per batch handed to the caster; 0: the caster's own
  // (RayCaster::candidateBudget). Tests set tiny budgets: batching must not change any answer.
  std::uint64_t candidateBudget = 0;
  // Build only the C-space primitives some query of the pair can reach (query_region.h; the
  // answers are the same), for obstacles of at least this many candidates (below it the region
  // costs more than it saves). ~0 builds every obstacle whole (the reference of the tests).
  std::uint64_t pruneFromCandidates = 1u << 16;
};

struct BlockingStats {
  CullStats cull;
  std::uint64_t partPairs = 0;        // ordered (A, B) pairs with any box-prefilter candidate
  std::uint64_t groupPairsBuilt = 0;  // polyhedral C-spaces built
  std::uint64_t primitives = 0;       // kept C-space primitives, summed over obstacles
  std::uint64_t anyHitQueries = 0;    // exact ray queries cast: samples and secondary stops
  std::uint64_t firstStopQueries = 0; // exact primary walks cast
  std::uint64_t raysCast = 0;         // anyHitQueries + firstStopQueries
  std::uint64_t deadSkipped = 0;      // samples/stops filled conservatively instead of cast
  std::uint64_t duplicateQueries = 0; // planned queries that were copies of another (not cast)
  std::uint64_t castCalls = 0;        // batches handed to the caster
  std::uint64_t regions = 0;          // obstacles built only where their queries reach
  double regionReachedSum = 0;        // sum of those regions' reached grid fractions
  // Wall seconds: the prefilter, building obstacles and queries, the caster's answers (which
  // overlap the next batch's building), the whole stage.
  double prefilterSeconds = 0, buildSeconds = 0, castSeconds = 0, totalSeconds = 0;
};

void computeBlocking(const Assembly& as, StaticInfo& info, TaskContext& ctx, const BlockingOptions& options,
                     RayCaster& caster, BlockingStats* stats = nullptr);
// With CpuRayCaster.
void computeBlocking(const Assembly& as, StaticInfo& info, TaskContext& ctx, const BlockingOptions& options,
                     BlockingStats* stats = nullptr);

}  // namespace dismantle::cspace
