#pragma once
// Partitions imported from the file's product structure (issue 21): the CAD subassemblies become
// the initial partition tree, named, before the unity fusion (§4.2.1, §3.4.1.1). The file's tree
// says how the parts were designed, not that a subassembly can leave as one (AS1's bolts pass
// through the plate with their nuts below it), so a plan stuck on an imported partition plans
// with it dissolved (Planner::plan); partitions the user fused are never dissolved.
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/plan/partition_tree.h"

namespace dismantle {

// Fuses, innermost first, each subassembly's members (its parts' leaves and its children's
// partitions) into one partition named as in the file. `tree` must be the naive one (one leaf per
// part under P0). A subassembly that does not fit (a part out of range or already taken, fewer
// than two members) is left out, so hostile input cannot break the tree's rules.
void importSubassemblies(PartitionTree& tree, const std::vector<Subassembly>& subs);

// The imported partitions to dissolve after a plan that is not solved, as few as the diagnosis
// allows (each round replans in milliseconds, so the file's tree stays where it does no harm):
// the stuck ones that hold required parts; if none, the others the diagnosis names (problems and
// their blockers); if none, every one peeling left in place. Only partitions peeling did not
// remove, and none the user marked required or gave a designated or extended action. Ascending;
// empty when the plan is solved or nothing imported is in the way.
std::vector<int> importedPartitionsToDissolve(const PartitionTree& tree, const PlanResult& plan);

}  // namespace dismantle
