#pragma once
// Everything the user edits about a disassembly problem (SPEC §2): the partition tree with its
// required flags, designated and extended actions, parts fixed in the planner, and erased
// blocking relations. A value type, so undo is a stack of previous values and "replan after an
// edit" can be compared with "plan this state from scratch".
#include <compare>
#include <vector>

#include "engine/plan/partition_tree.h"

namespace dismantle {

// "Part `part`, moving with action `key`, is not blocked by part `blocker`" (§3.4.3).
struct ErasedRelation {
  int part = 0;
  ActionKey key;
  int blocker = 0;
  auto operator<=>(const ErasedRelation&) const = default;
};

struct ProblemState {
  PartitionTree tree;
  std::vector<bool> plannerFixed;       // per part: fixed in the planner on top of preprocessing
  std::vector<ErasedRelation> erased;   // ascending, unique
  bool operator==(const ProblemState&) const = default;
};

}  // namespace dismantle
