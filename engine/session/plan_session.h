#pragma once
// The planner of the open document (SPEC §4, thesis §4.2): the engine's stateful Planner plus
// what the workbench derives from it for drawing — which parts are required, involved in the
// path or named by the diagnosis, how partitions are labelled, and the free/blocked state of
// every evaluated action of a partition in the assembly as it stands (the removal-action editor).
// Owns shared references to the assembly and static information the planner points into.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/plan/interference.h"
#include "engine/plan/peeling.h"
#include "engine/plan/planner.h"
#include "engine/plan/tolerant_plan.h"

namespace dismantle {

class PlanSession {
 public:
  PlanSession(std::shared_ptr<const Assembly> assembly, std::shared_ptr<const StaticInfo> info);

  Planner& planner() { return *planner_; }
  const Planner& planner() const { return *planner_; }
  const Assembly& assembly() const { return *assembly_; }
  const StaticInfo& info() const { return *info_; }
  // The plan of the current state; replanned on first use after an edit (the planner caches it).
  // Steps over the tolerance are infeasible (SPEC §3.2): the planner's information gains their
  // relations and plans again until none is left, as `dismantle plan` does (tolerant_plan.h).
  const PlanResult& plan();

  // The partition a click on `part` acts on: the child of P0 holding it, the piece that is
  // removed as one from the assembly (§3.4.1.1).
  int topPartitionOf(int part) const;
  // "P12  anvil_screw +3" for fused partitions, the file's name for imported ones
  // ("l-bracket-assembly_1"), the part name for leaves.
  std::string label(int partition) const;
  std::string partNames(int partition, std::size_t max = 3) const;

  // Per part: inside a required partition.
  std::vector<char> requiredParts() const;
  // The same for one part (its leaf or a partition above it is required).
  bool partRequired(int part) const;
  // Per part: in a partition of the pruned plan's sequence (or required).
  std::vector<char> involvedParts();
  // Per part: in a partition the diagnosis names (stuck, problem, futile, circular, no actions).
  std::vector<char> problemParts();
  // Per part: in suggestion i of the plan (its stuck partition and the ones to fuse with it);
  // empty when the plan has no suggestion i.
  std::vector<char> suggestionParts(std::size_t i);
  // The plan's step for this partition, if the pruned plan removes it.
  const SequenceStep* stepOf(int partition);

  // One evaluated action of a partition, evaluated against its siblings all in place: free
  // (with the motion planning would use) or blocked, and the partitions it has blocking relations
  // with. The designated action is evaluated with its designated sample / stop.
  struct ActionState {
    ActionKey key;
    bool designated = false;
    std::optional<ChosenAction> free;  // empty: blocked
    std::vector<int> blockers;         // partitions
    std::vector<StopState> stops;      // dual: per stop of the dual chain (the editor's strip)
  };
  std::vector<ActionState> actionStates(int partition) const;
  // Per stop of the partition's dual action `key`, with every sibling in place (as actionStates):
  // what the free-stop marks on the 3D arrows show. Empty for other actions.
  std::vector<StopState> dualStops(int partition, const ActionKey& key) const;
  // The same at the peeling phase in which the plan removes the partition (the siblings removed
  // before then are gone), so the marks agree with the stop the plan chose. Empty when the plan
  // does not remove it.
  std::vector<StopState> dualStopsWhenRemoved(int partition, const ActionKey& key);

  // Per step of the current plan's sequence, its interference with the original meshes (SPEC
  // §3.2), measured by plan() (pairs are memoised across plans).
  const std::vector<StepInterference>& interference();
  const InterferenceMeter& meter();
  // Steps of the current plan still above the tolerance (extended motions, which are taken as
  // the user drew them, or the round limit): they pass only because of shrinking.
  std::size_t stepsOverTolerance();
  // The deepest interference among the plan's steps that remove these partitions (an animation
  // phase's actors), with its step; depth 0 and no parts when none interferes.
  StepInterference deepestInterference(const std::vector<int>& partitions);
  // The relations interference added to the preprocessed information in this session.
  std::size_t toleranceRelations() const { return toleranceRelations_; }

 private:
  std::shared_ptr<const Assembly> assembly_;
  std::shared_ptr<const StaticInfo> info_;
  CheckedInfo checked_;  // what the planner plans on: info_ plus the tolerance's relations
  std::unique_ptr<Planner> planner_;
  std::unique_ptr<InterferenceMeter> meter_;
  std::uint64_t checkedPlan_ = 0;  // Planner::PlanStats::plans when plan() last checked
  TolerantPlan tolerant_;
  std::size_t toleranceRelations_ = 0;
};

}  // namespace dismantle
