#include "gpu/cuda_backend.h"

#include "engine/preprocess/backend.h"
#include "engine/preprocess/cspace/blocking.h"
#include "engine/preprocess/stages.h"
#include "gpu/cuda_ray_caster.h"
#include "gpu/cuda_safety_radius.h"
#include "gpu/device_query.h"

namespace dismantle::gpu {

void computeBlockingCuda(const Assembly& as, StaticInfo& info, TaskContext& ctx) {
  CudaRayCaster caster;
  cspace::computeBlocking(as, info, ctx, cspace::BlockingOptions{}, caster);
}

std::vector<Mesh> shrinkShapesCuda(const Assembly& as, const PreprocessParams& params, TaskContext& ctx) {
  CudaSafetyRadii radii;
  return shrinkShapes(as, params, ctx, radii);
}

void registerCudaBackend() {
  PreprocessBackend b;
  b.name = "cuda";
  b.unavailableReason = [] { return cudaUnavailableReason(); };
  // Blocking (§4.1.5) and shrinking's safety radii (§4.1.3.1) are the heavy parts; contacts,
  // directions and unities stay the CPU reference (a few percent of the time).
  b.stages = [](const PreprocessStages& cpu) {
    warmUpCudaDevice();  // chosen before the model is read: the context is ready by the first kernel
    PreprocessStages s = cpu;
    s.shrink = shrinkShapesCuda;
    s.blocking = computeBlockingCuda;
    return s;
  };
  registerPreprocessBackend(std::move(b));
}

}  // namespace dismantle::gpu
