#pragma once
// Plans whose steps the real parts can perform (SPEC §3.2: steps whose interference with the
// original meshes exceeds τ are infeasible). With shrinking bounded by τ/2 per part this mostly
// follows from the blocking relations themselves; where it does not (a step the shrunk meshes
// pass but the originals interfere with by more than τ), the pair becomes a blocking relation of
// exactly that motion — the singular sample, the dual stop, or the dual chain from that stop on
// when its primary leg already interferes — and the problem is planned again. Interference is a
// property of a pair and a motion, independent of the other parts, so a relation added once is
// right for every later plan.
#include <vector>

#include "engine/plan/interference.h"
#include "engine/plan/planner.h"

namespace dismantle {

struct AddedRelation {
  int part = 0;
  ActionKey key;
  int blocker = 0;
  int sample = -1;      // singular: the sample now blocked
  int stop = -1;        // dual: the stop now blocked (secondary), or
  bool primary = false;  // ... every stop from `stop` on (primary leg)
  double depth = 0;     // the interference that made it
};

struct TolerantPlan {
  PlanResult plan;
  std::vector<StepInterference> interference;  // per plan.sequence step
  std::vector<AddedRelation> added;             // relations added to the static information
  int rounds = 1;                               // plans made
  // Steps still over τ: extended motions (the user's polyline is taken as given), or the round
  // limit was reached.
  std::vector<int> overTolerance;  // indices into plan.sequence
};

// Adds the relations to `info` (a copy the caller owns; the planner must be rebuilt on it) for
// every step of `plan` over the meter's tolerance. Returns the relations added.
std::vector<AddedRelation> addRelationsForSteps(StaticInfo& info, const Assembly& as, const PlanResult& plan,
                                                const PartitionTree& tree, const std::vector<StepInterference>& steps,
                                                const InterferenceMeter& meter);

// Plans `state` on `info`, adding relations until every step is within τ (or maxRounds plans).
// `info` is modified (relations added); planners are built on it per round.
TolerantPlan planWithinTolerance(const Assembly& as, StaticInfo& info, const ProblemState& state,
                                 const InterferenceMeter& meter, int maxRounds = 32);

}  // namespace dismantle
