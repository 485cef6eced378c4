#pragma once
// The CUDA preprocessing backend (SPEC §3: results bit-identical to the CPU reference).
// app/main.cpp calls registerCudaBackend() when DISMANTLE_HAS_CUDA is defined; engine/ never
// sees CUDA. On a machine without a usable device the backend stays registered and says why,
// so `--backend auto` falls back to the CPU with a note and `--backend cuda` is a clear error.
#include "engine/assembly/assembly.h"
#include "engine/core/task.h"
#include "engine/preprocess/static_info.h"

namespace dismantle::gpu {

// Registers "cuda" with registerPreprocessBackend (engine/preprocess/backend.h). Idempotent.
void registerCudaBackend();

// The blocking stage on the GPU (same contract as computeBlockingCpu in stages.h). Throws Error
// when no usable device is present.
void computeBlockingCuda(const Assembly& as, StaticInfo& info, TaskContext& ctx);

// The shrinking stage with the safety radii on the GPU (same contract as shrinkShapes in
// stages.h, the same shapes bit for bit). Throws Error when no usable device is present.
std::vector<Mesh> shrinkShapesCuda(const Assembly& as, const PreprocessParams& params, TaskContext& ctx);

}  // namespace dismantle::gpu
