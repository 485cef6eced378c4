#pragma once
// Peeling (Alg. 4.1–4.3, §3.4.2.1): phase by phase, every observed partition with a free action is
// removed; children of removed partitions that contain required partitions become observed.
//
// Freedom is evaluated against the state at the start of the phase. A part q blocks partition X
// (parent P) iff q ∈ P \ X and the child of P containing q has not been removed. Because children
// are observed only after their parent went, the removed ancestors of a part form a prefix of its
// ancestor chain; removedDepth[q] (depth of the deepest removed one) answers "present for P" as
// removedDepth[q] ≤ depth(P). Membership in P and X is an interval test on a DFS numbering of the
// leaves. Only partitions that lost a blocker in the last phase are re-evaluated.
#include <optional>
#include <vector>

#include "engine/plan/blocking_index.h"
#include "engine/plan/problem_state.h"

namespace dismantle {

class PeelingRun {
 public:
  PeelingRun(const BlockingIndex& index, const ProblemState& state);

  // Runs Alg. 4.1 to the end; returns the phases (the last phase removed the last required one, or
  // peeling got stuck).
  std::vector<PeelingPhase> peel();
  bool solved() const { return requiredLeft_ == 0; }

  // The free action X would be removed with right now (designated one only, if set), chosen by
  // Alg. 4.3: singular before dual, then the one that leaves BB0 soonest.
  std::optional<ChosenAction> evaluate(int x) const;
  // Partitions (siblings of X in its parent, or X's parent) that the chosen instance needed gone:
  // the direct blockers of Alg. 4.4.
  std::vector<int> instanceBlockers(int x, const ChosenAction& a) const;
  // Diagnosis helpers at the current state: for every action of X (only the designated one if
  // set), the partitions blocking it; and whether fixed parts alone block it.
  std::vector<Problem::ActionBlockers> activeBlockers(int x) const;
  bool blockedByFixedAlone(int x) const;
  bool hasAnyAction(int x) const;
  // Keys of the evaluated actions X has (those every part of X has; none if X holds a fixed part).
  std::vector<ActionKey> actionKeys(int x) const;

  bool removed(int x) const { return removedNode_[x] != 0; }
  bool observed(int x) const { return observedNode_[x] != 0; }
  bool containsRequired(int x) const { return containsRequired_[x] != 0; }
  const std::vector<int>& observedList() const { return observedList_; }
  int requiredLeft() const { return requiredLeft_; }
  const PartitionTree& tree() const { return state_->tree; }
  bool partFixed(int part) const { return fixed_[part] != 0; }
  Aabb partitionBox(int x) const;

 private:
  struct Member {
    int part;
    int index;  // into the part's singular or dual list
  };
  struct PartitionAction {
    ActionKey key;
    std::vector<Member> members;
  };
  std::vector<PartitionAction> actionsOf(int x) const;
  bool isActive(int q, int x) const;
  bool erasedRel(int part, const ActionKey& key, int blocker) const;
  // Evaluations of one action at the current state; fill `chosen` when free.
  bool singularFree(int x, const PartitionAction& a, const Designation* des, ChosenAction& chosen) const;
  bool dualFree(int x, const PartitionAction& a, const Designation* des, ChosenAction& chosen) const;
  bool extendedFree(int x, ChosenAction& chosen) const;
  // Blocking parts of an action at the current state; `onlyFixed` restricts to fixed parts.
  std::vector<int> blockingParts(int x, const PartitionAction& a, bool onlyFixed) const;
  std::vector<int> partsToPartitions(int x, const std::vector<int>& parts) const;
  void observe(int x);

  const BlockingIndex* index_;
  const ProblemState* state_;
  std::vector<int> pos_;          // per part: DFS leaf number
  std::vector<int> lo_, hi_;      // per node: leaf interval
  std::vector<int> depth_;        // per node
  std::vector<char> containsRequired_, fixedNode_, fixed_, hasErased_;
  std::vector<int> removedDepth_;  // per part
  std::vector<char> removedNode_, observedNode_, dirty_;
  std::vector<int> observedOf_;   // per part: the observed partition containing it, or −1
  std::vector<int> observedList_;
  std::vector<int> extendedObserved_;
  int requiredLeft_ = 0;
};

// Distance a box moving along unit d travels until it no longer overlaps bb (0 if it doesn't).
double exitDistance(const Aabb& box, const Aabb& bb, const Vec3& d);

}  // namespace dismantle
