#pragma once
// Dependency hierarchy (Alg. 4.4, §3.4.2.2) and the pruned plan: only required partitions and
// their direct and indirect blockers stay (a child also depends on its parent's removal); layer 0
// holds the partitions nothing depends on (the required ones, less those other required ones
// need first); every other partition sits one layer above its latest-removed dependent, i.e. it is
// removed as late as possible. Animation phases are the layers in removal order, with similar
// partitions (same part groups and same action) next to each other (§3.4.4.2).
#include <functional>
#include <map>
#include <vector>

#include "engine/plan/partition_tree.h"

namespace dismantle {

struct HierarchyInput {
  const std::vector<PeelingPhase>* peeling = nullptr;
  const std::map<int, std::vector<int>>* blockers = nullptr;  // per actor: direct blocker partitions
  std::vector<int> required;                                  // required partitions that were removed
  const PartitionTree* tree = nullptr;
  const std::vector<int>* groupOfPart = nullptr;
  // Instead of `blockers`: computes an actor's direct blockers on demand (only the partitions
  // reachable from the required ones are asked, once each).
  std::function<std::vector<int>(int)> blockersOf;
};

// Fills out.layers, out.phases and out.sequence.
void buildHierarchy(const HierarchyInput& in, PlanResult& out);

}  // namespace dismantle
