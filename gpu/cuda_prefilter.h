#pragma once
// The box prefilter of the blocking stage (§3.3.5.4) on the device: every ordered part pair's
// box C-space against every sample ray, primary ray and dual chain (box_cspace_impl.h, the same
// DISMANTLE_HD functions the host runs, built with --fmad=false, so the candidates are identical).
#include <vector>

#include "engine/preprocess/cspace/ray_caster.h"

namespace dismantle::gpu {

using cspace::PairTask;
using cspace::PrefilterInput;

// Fills `out` with the pairs that have any candidate, sorted by (a, b), exactly as the host
// prefilter would. Polls ctx between chunks of moving parts.
void prefilterOnDevice(const PrefilterInput& in, std::vector<PairTask>& out, TaskContext& ctx);

}  // namespace dismantle::gpu
