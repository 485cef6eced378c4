#pragma once
// The blocking stage (SPEC §3.5–3.8, thesis §3.3.5, §4.1.5) reorganised for a batch processor:
// the same prefilter, fixed-part occlusion and conservative filling of dead samples/stops as the
// CPU reference (engine/preprocess/cspace/blocking.h documents that contract), but every exact
// ray query of many group pairs is collected first and answered by one RayCaster call. With the
// CpuRayCaster it must equal computeBlockingCpu exactly (tests/gpu/ checks this on every build,
// GPU or not); with the CudaRayCaster it is the CUDA blocking stage.
#include <cstdint>

#include "engine/assembly/assembly.h"
#include "engine/core/task.h"
#include "engine/preprocess/static_info.h"
#include "gpu/ray_caster.h"

namespace dismantle::gpu {

struct BatchOptions {
  // Upper bound of candidate C-space primitives (before culling) built per cast call; bounds
  // host and device memory (a kept primitive costs ~28 bytes plus its BVH share).
  std::uint64_t candidateBudget = 64ull << 20;
};

struct BatchStats {
  std::uint64_t partPairs = 0;        // ordered pairs with a box-prefilter candidate
  std::uint64_t groupPairsBuilt = 0;  // C-space obstacles built
  std::uint64_t primitives = 0;       // kept C-space primitives, summed over obstacles
  std::uint64_t anyHitQueries = 0;
  std::uint64_t firstStopQueries = 0;
  std::uint64_t castCalls = 0;
  double prefilterSeconds = 0, buildSeconds = 0, castSeconds = 0, totalSeconds = 0;
};

void computeBlockingBatched(const Assembly& as, StaticInfo& info, TaskContext& ctx, RayCaster& caster,
                            const BatchOptions& options = {}, BatchStats* stats = nullptr);

}  // namespace dismantle::gpu
