#include "gpu/cuda_backend.h"

#include "engine/preprocess/backend.h"
#include "engine/preprocess/cspace/blocking.h"
#include "gpu/cuda_ray_caster.h"
#include "gpu/device_query.h"

namespace dismantle::gpu {

void computeBlockingCuda(const Assembly& as, StaticInfo& info, TaskContext& ctx) {
  CudaRayCaster caster;
  cspace::computeBlocking(as, info, ctx, cspace::BlockingOptions{}, caster);
}

void registerCudaBackend() {
  PreprocessBackend b;
  b.name = "cuda";
  b.unavailableReason = [] { return cudaUnavailableReason(); };
  // The blocking stage is the heavy one (§4.1.5); the other stages stay the CPU reference.
  b.stages = [](const PreprocessStages& cpu) {
    PreprocessStages s = cpu;
    s.blocking = computeBlockingCuda;
    return s;
  };
  registerPreprocessBackend(std::move(b));
}

}  // namespace dismantle::gpu
