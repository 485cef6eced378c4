#pragma once
// Plans whose steps the real parts can perform (SPEC §3.2: steps whose interference with the
// original meshes exceeds τ are infeasible). With shrinking bounded by τ/2 per part this mostly
// follows from the blocking relations themselves; where it does not (a step the shrunk meshes
// pass but the originals interfere with by more than τ), the pair becomes a blocking relation of
// exactly that motion — the singular sample, the dual stop, or the dual chain from that stop on
// when its primary leg already interferes — and the problem is planned again. Interference is a
// property of a pair and a motion, independent of the other parts, so a relation added once is
// right for every later plan.
#include <memory>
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

// The information a planner plans on: the preprocessed one until interference adds a relation,
// then a copy of it with the relations (made once, on the first: most plans need none, and the
// shrunk shapes of a large model are worth not copying).
class CheckedInfo {
 public:
  explicit CheckedInfo(const StaticInfo& original) : original_(&original) {}
  const StaticInfo& current() const { return copy_ ? *copy_ : *original_; }
  const StaticInfo& original() const { return *original_; }
  StaticInfo& writable();
  bool changed() const { return copy_ != nullptr; }

 private:
  const StaticInfo* original_;
  std::unique_ptr<StaticInfo> copy_;
};

struct TolerantPlan {
  std::vector<StepInterference> interference;  // per step of the planner's plan().sequence
  std::vector<AddedRelation> added;             // relations added to the information this time
  int rounds = 1;                               // plans made
  // Steps still over τ: extended motions (the user's polyline is taken as given), or the round
  // limit was reached.
  std::vector<int> overTolerance;  // indices into plan().sequence
};

// The relations that make every step of `plan` over the meter's tolerance infeasible: each
// moving part against each part present that it passes into by more than τ.
std::vector<AddedRelation> relationsForSteps(const StaticInfo& info, const Assembly& as, const PlanResult& plan,
                                             const PartitionTree& tree, const std::vector<StepInterference>& steps,
                                             const InterferenceMeter& meter);
void addRelations(StaticInfo& info, const std::vector<AddedRelation>& relations);

// Plans the planner's state; while a step is over τ, adds its relations to `info` and rebases
// the planner on it (Planner::rebase: state and undo history kept), at most maxRounds plans.
// The planner must plan on info.current(); afterwards planner.plan() is the plan.
TolerantPlan planWithinTolerance(Planner& planner, CheckedInfo& info, const InterferenceMeter& meter,
                                 int maxRounds = 32);

}  // namespace dismantle
