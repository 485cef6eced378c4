#pragma once
// Slow, obviously-right peeling (SPEC §4.2–4.3, Alg. 4.1–4.3) straight from the static
// information: every phase re-evaluates every observed partition, presence is a set of removed
// partitions, blockers are found by walking up the tree. For testing PeelingRun.
#include <vector>

#include "engine/plan/blocking_index.h"
#include "engine/plan/problem_state.h"

namespace dismantle::test {

std::vector<PeelingPhase> naivePeel(const BlockingIndex& index, const ProblemState& state, bool& solved);

}  // namespace dismantle::test
