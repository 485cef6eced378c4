#pragma once
// Vocabulary of the planning module (SPEC §4, thesis §3.4): removal-action identities, designated
// actions, and the results of planning (peeling phases, dependency layers, animation phases,
// failure diagnosis, explosion layout).
#include <array>
#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/geometry/types.h"

namespace dismantle {

enum class ActionType : std::uint8_t { Singular = 0, Dual = 1, Extended = 2 };

// Identity of a removal action across parts: "identified by equal direction vectors" (§3.4.1.1).
// Directions are compared after rounding to 1e-9, so members of a part group and the world axes
// of different parts share keys; an extended action has one key per partition (type only).
struct ActionKey {
  ActionType type = ActionType::Singular;
  std::array<std::int64_t, 6> q{};
  auto operator<=>(const ActionKey&) const = default;
};
ActionKey singularKey(const Vec3& dir);
ActionKey dualKey(const Vec3& primary, const Vec3& secondary);
ActionKey extendedKey();

// A designated removal action (§3.4.1.2, SPEC §4.8): the action, and for a singular one optionally
// the sample, for a dual one optionally the stop. Extended motions are set separately (they are
// designated automatically, §3.4.2.1).
struct Designation {
  ActionKey key;
  std::optional<int> sample;  // singular only: k = j·res + i
  std::optional<int> stop;    // dual only
  bool operator==(const Designation&) const = default;
};

// The action a partition was removed with, as planning chose it.
struct ChosenAction {
  ActionType type = ActionType::Singular;
  ActionKey key;
  Vec3 dir = Vec3::Zero();        // singular: nominal direction d
  int sample = -1;                // singular: the free sample used
  Vec3 sampleDir = Vec3::Zero();  // singular: that sample's direction (what is animated)
  Vec3 primary = Vec3::Zero(), secondary = Vec3::Zero();  // dual
  int stop = -1;                                          // dual
  std::vector<Vec3> legs;         // extended: the polyline, last leg goes to infinity
  double exitDistance = 0;        // path length until the partition's box leaves BB0 (Alg. 4.3 score)
  // The motion as translations: the last one continues to infinity.
  std::vector<Vec3> path(double delta) const;
  bool operator==(const ChosenAction&) const = default;
};

struct Actor {
  int partition = 0;
  ChosenAction action;
  bool operator==(const Actor&) const = default;
};

// One peeling phase Φt: the partitions removed at time t (Alg. 4.1).
struct PeelingPhase {
  std::vector<Actor> actors;  // ascending partition id
  bool operator==(const PeelingPhase&) const = default;
};

struct Problem {
  int partition = 0;
  // "stuck" (required, not removable), "problem" (irremovable blocker without designated action,
  // §3.4.3), "futile" (designated action blocked by a fixed part), "circular" (designated actions
  // blocking each other), "no_actions" (contains a fixed part or shares no evaluated action).
  std::string reason;
  std::vector<int> blockers;  // partitions
  // For "stuck": per action of the partition, the partitions blocking it right now.
  struct ActionBlockers {
    ActionKey key;
    std::vector<int> blockers;
    bool operator==(const ActionBlockers&) const = default;
  };
  std::vector<ActionBlockers> perAction;
  // The partition named in most of perAction (−1: none) and in how many of its actions.
  int mostBlocking = -1;
  int mostBlockingCount = 0;
  // The smallest set of removable partitions (siblings) whose removal would free one action of
  // this partition (at one sample or stop), and that action; empty when only fixed parts block
  // every action or the partition has none. Filled for "stuck" and "problem" partitions.
  std::vector<int> freedByRemoving;
  std::optional<ActionKey> freedAction;
  bool freedByFusing = false;  // fusing it with freedByRemoving frees the fused partition too
  // The blockers that hold a fixed part (ascending), for "stuck" and "problem": the sentence names
  // them when nothing removable would free the partition (issue 21: "lid is fixed").
  std::vector<int> fixedBlockers;
  bool operator==(const Problem&) const = default;
};

// A required partition that peeling could not split off from the partition it sits in (a unity
// fused by §3.4.1.1, or any fused partition whose children block each other in every evaluated
// action): the smallest removed partition enclosing it is removed as the target instead.
struct InseparableSet {
  int target = 0;               // removed by the plan in one step
  std::vector<int> stuck;       // observed children of target that could not leave it (ascending)
  std::vector<int> required;    // required partitions that come out inside target (ascending)
  std::vector<int> together;    // parts still in target when it leaves (ascending part index)
  bool operator==(const InseparableSet&) const = default;
};

// A set of sibling partitions that, fused with a stuck partition, can leave as one along an
// evaluated action with the rest in place (suggestions.h).
struct FusionSuggestion {
  int stuck = 0;                 // the stuck partition
  std::vector<int> partitions;   // its siblings to fuse with it (ascending)
  ActionKey key;                 // the action the fused partition is free along
  int k = 0;                     // at this sample (singular) or stop (dual)
  bool connected = true;         // the fused parts touch each other (one contact-connected piece)
  std::vector<int> frees;        // required partitions among the fused ones (ascending)
  // The fallback when every set holding the stuck partition reaches a fixed part: `partitions`
  // alone (the stuck one stays) leave as one along `key`, after which the stuck partition can
  // leave; `frees` then names the stuck partition.
  bool detach = false;
  // The partitions to fuse: the stuck one first (unless detached), then `partitions`.
  std::vector<int> fused() const {
    std::vector<int> ids;
    if (!detach) ids.push_back(stuck);
    ids.insert(ids.end(), partitions.begin(), partitions.end());
    return ids;
  }
  bool operator==(const FusionSuggestion&) const = default;
};

struct SequenceStep {
  int partition = 0;
  int phase = 0;  // animation phase
  int layer = 0;  // dependency layer (0 = required)
  ChosenAction action;
  std::vector<int> dependencies;  // direct dependencies (Alg. 4.4 dep set)
  bool operator==(const SequenceStep&) const = default;
};

// An imported partition (a subassembly of the file, issue 21) that the planner dissolved because
// it could not leave as one: its children were planned in its place (Planner::plan).
struct DissolvedPartition {
  int partition = 0;       // its id (no longer alive)
  std::string name;        // the file's name
  std::vector<int> parts;  // ascending part index
  bool operator==(const DissolvedPartition&) const = default;
};

struct PlanResult {
  bool solved = false;
  std::vector<PeelingPhase> peeling;          // every removal peeling did
  std::vector<std::vector<int>> layers;       // dependency layers, layer 0 = required
  std::vector<std::vector<int>> phases;       // animation phases (layers in removal order)
  std::vector<SequenceStep> sequence;         // pruned plan in removal order
  std::vector<Problem> problems;              // empty when solved
  std::vector<InseparableSet> inseparable;    // required partitions that come out with others
  std::vector<FusionSuggestion> suggestions;  // when not solved: what to fuse (suggestions.h)
  std::vector<DissolvedPartition> dissolved;  // since the last edit, in the order dissolved
  std::size_t peeledCount() const;
  bool operator==(const PlanResult&) const = default;
};

}  // namespace dismantle
