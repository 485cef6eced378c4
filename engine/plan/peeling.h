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
//
// Replay (incremental peeling): a run may reuse an earlier run of another state. A partition's
// outcome in a phase (free, and with which action) is a function of its own evaluation inputs
// (parts, parent's parts, designation, extended motion, fixed flags and erased relations of its
// parts) and of which of its blocker parts are still present in its context. A partition is "in
// sync" while its inputs are unchanged, it was observed in the same phase in both runs, and every
// removal event (part, context, phase) it could see happened identically in both; its outcome is
// then the earlier run's, and only the partitions out of sync are evaluated. The result equals a
// fresh run exactly (the edits tests compare the two after every edit).
#include <optional>
#include <utility>
#include <vector>

#include "engine/plan/blocking_index.h"
#include "engine/plan/problem_state.h"

namespace dismantle {

// What a run did beyond its phases, so that a later run can replay it.
struct PeelRecord {
  std::vector<int> observedAt;               // per node id: phase it was observed in, −1 never
  std::vector<int> eventStart;               // per phase: first event (one more entry at the end)
  std::vector<std::pair<int, int>> events;   // (part, context partition) removed in that phase
  bool stuck = false;                        // ended on an empty phase: later phases stay empty
};

// An earlier run to reuse: its phases and record, and per node id of the new tree whether the
// node's evaluation inputs changed (see changedPartitions).
struct PeelReuse {
  const std::vector<PeelingPhase>* phases = nullptr;
  const PeelRecord* record = nullptr;
  const std::vector<char>* changed = nullptr;
};

// Per node id of `now`: 1 where a partition's evaluation inputs differ from `before` (see above).
std::vector<char> changedPartitions(const ProblemState& before, const ProblemState& now);

// A stop of a dual chain: past the nearest active primary blocker (unreachable), reachable but
// with a non-empty active secondary set (blocked), or free to turn into the secondary direction.
enum class StopState : std::uint8_t { Unreachable, Blocked, Free };

class PeelingRun {
 public:
  PeelingRun(const BlockingIndex& index, const ProblemState& state);

  // Runs Alg. 4.1 to the end; returns the phases (the last phase removed the last required one, or
  // peeling got stuck). With `reuse`, replays that run where it is in sync; with `record`, fills it.
  std::vector<PeelingPhase> peel(const PeelReuse* reuse = nullptr, PeelRecord* record = nullptr);
  // Partitions evaluated in the last peel (a measure of the work done).
  std::size_t evaluations() const { return evaluations_; }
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
  // The fewest sibling partitions whose removal would free X along one of its actions (at one
  // sample of a singular action, one stop of a dual one; only the designated or extended action if
  // set), never a partition holding a fixed part; ties go to the first action (singular first).
  // Empty partitions and no key when none exists.
  // Among sets of that size, one whose fusion with X frees the fused partition too is preferred
  // (fusionFrees; never claimed for an extended motion, which is swept for X alone).
  struct FreeingSet {
    std::vector<int> partitions;
    std::optional<ActionKey> key;
    bool fusionFrees = false;
  };
  FreeingSet smallestFreeingSet(int x) const;
  // The sibling partitions that must move with X for the fused set to be free along `key` at
  // sample / stop k with everything else in place: the closure of {X} under "blocked by" at
  // (key, k) (Wilson's non-directional blocking graph, one direction). Empty optional when the
  // closure reaches a partition holding a fixed part, one without that action, or one with an
  // extended motion; an empty set when X alone is free there. Ascending.
  std::optional<std::vector<int>> fusionClosure(int x, const ActionKey& key, int k) const;
  // The same closure from several sibling seeds, with `gone` partitions (by id; may be empty)
  // treated as already removed and failing as well when it reaches `anchor` (−1: none): the
  // smallest set holding the seeds that leaves as one with the anchor in place. Seeds included.
  std::optional<std::vector<int>> closureOf(std::vector<int> seeds, const ActionKey& key, int k, int anchor,
                                            const std::vector<char>& gone) const;
  // How many instances an action has: res² samples for a singular one, n stops for a dual one.
  int instanceCount(const ActionKey& key) const;
  // Whether X, or X fused with some siblings, could leave along one of its actions once the `gone`
  // partitions are out (some closure of X at some sample / stop avoids every fixed part).
  bool freeableWithout(int x, const std::vector<char>& gone) const;
  // The siblings blocking X along any of its actions at the current state (ascending).
  std::vector<int> directBlockers(int x) const;
  // Keys of the evaluated actions X has (those every part of X has; none if X holds a fixed part).
  std::vector<ActionKey> actionKeys(int x) const;
  // Per stop k of X's dual action `key` at the current state (§3.3.5.3, Fig. 3.17): which stops
  // of the dual chain the removal-action editor can offer. Empty when X has no such dual action.
  std::vector<StopState> dualStopStates(int x, const ActionKey& key) const;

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
  // An action all parts of X have: the first part's entry, and the other parts' members in
  // NodeActions::more[moreBegin, moreEnd).
  struct PartitionAction {
    const PartActionRef* ref;
    int moreBegin, moreEnd;
    const ActionKey& key() const { return ref->key; }
  };
  struct NodeActions {
    std::vector<PartitionAction> actions;
    std::vector<Member> more;
  };
  // Built once per run and partition, on first use.
  const NodeActions& actionsOf(int x) const;
  template <class F>
  void forMembers(int x, const NodeActions& na, const PartitionAction& a, F&& f) const;
  bool isActive(int q, int x) const;
  bool erasedRel(int part, const ActionKey& key, int blocker) const;
  // Evaluations of one action at the current state; fill `chosen` when free.
  bool singularFree(int x, const NodeActions& na, const PartitionAction& a, const Designation* des,
                    ChosenAction& chosen) const;
  bool dualFree(int x, const NodeActions& na, const PartitionAction& a, const Designation* des, ChosenAction& chosen) const;
  // The dual chain at the current state: returns the first unreachable stop (min over active
  // primary blockers) and, for limit > 0, sets bit k of covered_ for each reachable blocked stop.
  int dualChain(int x, const NodeActions& na, const PartitionAction& a) const;
  bool extendedFree(int x, ChosenAction& chosen) const;
  // Blocking parts of an action at the current state; `onlyFixed` restricts to fixed parts.
  std::vector<int> blockingParts(int x, const NodeActions& na, const PartitionAction& a, bool onlyFixed) const;
  std::vector<int> partsToPartitions(int x, const std::vector<int>& parts) const;
  // The active blocker parts of X's action `a` at sample k (singular) or stop k (dual), appended.
  void blockersAt(int x, const NodeActions& na, const PartitionAction& a, int k, std::vector<int>& parts) const;
  // Whether X fused with these siblings would be free along `key` at sample / stop k.
  bool fusionFrees(int x, const std::vector<int>& set, const ActionKey& key, int k) const;
  const Aabb& partitionBoxCached(int x) const;
  void observe(int x, int phase, const PeelReuse* reuse);
  void markDirty(int y, std::vector<int>& dirtyList);
  // Marks X out of sync, and its blocker parts as watched (their removals must wake X).
  void setOutOfSync(int x);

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
  // Replay: per node, the phase it was observed in and whether it is out of sync.
  std::vector<int> observedAt_;
  std::vector<char> outOfSync_;
  std::vector<char> watched_;  // per part: blocks some out-of-sync partition (empty until one is)
  std::size_t evaluations_ = 0;
  // Per-run caches and scratch (mutable: filled by const evaluations).
  mutable std::vector<std::optional<NodeActions>> actionCache_;
  mutable std::vector<std::optional<Aabb>> boxCache_;
  mutable std::vector<std::uint64_t> covered_;
};

template <class F>
void PeelingRun::forMembers(int x, const NodeActions& na, const PartitionAction& a, F&& f) const {
  f(Member{tree().node(x).parts[0], a.ref->index});
  for (int k = a.moreBegin; k < a.moreEnd; ++k) f(na.more[k]);
}

// Distance a box moving along unit d travels until it no longer overlaps bb (0 if it doesn't).
double exitDistance(const Aabb& box, const Aabb& bb, const Vec3& d);

}  // namespace dismantle
