#pragma once
// Required partitions that cannot be split off (issue 17). Peeling is top-down (§4.2.3.2): the
// children of a removed partition that hold required ones are observed next, and only against
// their siblings (Alg. 4.2 keeps blockers inside the parent). When peeling stops (no observed
// partition is free, Alg. 4.1's fixpoint) an observed partition whose parent was removed can
// never leave that parent: its siblings that would have to go first are not observed (they hold
// nothing required) or are stuck with it. That is the case of a unity (§3.4.1.1: fused because
// "there is no possibility for automatically detecting a way to remove the stuck parts one by
// one") and of any fused partition whose children block each other in every evaluated action.
// The removed parent is then the smallest removable partition enclosing the required ones, and
// the plan takes it as their target: it comes out as one step, the stuck ones inside it.
//
// A partition with a designated or extended action is not settled this way: the user asked for
// that motion, and the diagnosis says why it fails (§3.4.3).
#include <vector>

#include "engine/plan/peeling.h"

namespace dismantle {

// On a run that peel() left unsolved: one set per removed parent of such stuck partitions, by
// ascending target id. Stuck partitions under P0 (no removed parent) are in none of them.
std::vector<InseparableSet> findInseparable(const PeelingRun& stuck);

// Whether the sets hold every required partition the run did not remove (then the plan is solved
// with their targets in place of those partitions).
bool coversRemainingRequired(const PeelingRun& run, const std::vector<InseparableSet>& sets);

}  // namespace dismantle
