#pragma once
// Subassemblies to fuse when a plan is stuck (issue 12; beyond the thesis, whose §6 names this
// as its main limit: parts that can only leave together are found only if the user fuses them).
// For a stuck partition X and every evaluated action and sample / stop k, the closure of X under
// "blocked by" at (action, k) is the smallest set that contains X and can leave as one with the
// rest in place (PeelingRun::fusionClosure; Wilson's non-directional blocking graph restricted to
// one direction). Sets holding a fixed part never leave. Distinct sets are offered smallest first,
// contact-connected ones (a subassembly that holds together) before the others; each says the
// action it enables and the required partitions that leave with it. Once fused, the planner plans
// inside the fused partition as usual (§3.4.1.1): which of its parts come off it, in which order.
// When every such closure reaches a fixed part, the fallback (Li et al. 2008's largest detachable
// subassembly, restricted to what holds X) offers sets *without* X that leave as one with X in
// place and after which X can leave (FusionSuggestion::detach; samples/trapped_key).
#include <vector>

#include "engine/plan/peeling.h"
#include "engine/plan/planner.h"
#include "engine/preprocess/sections.h"

namespace dismantle {

// Suggestions for the stuck partitions of a plan that was not solved, at most `perStuck` each.
// Sets spanning two separator sections are not offered (§3.3.1).
std::vector<FusionSuggestion> suggestFusions(const PeelingRun& stuck, const std::vector<Problem>& problems,
                                             const StaticInfo& info, const Sections& sections,
                                             std::size_t perStuck = 3);

// Fuses suggestions into the planner until its plan is solved or none is left: per round, the
// first suggestion of every stuck partition whose sets do not overlap one taken before in the
// round; each fusion is one undoable edit. Returns the fusions made (their new partition ids).
std::vector<int> fuseSuggestions(Planner& planner, int maxRounds = 64);

}  // namespace dismantle
