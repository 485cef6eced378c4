#pragma once
// The CUDA ray caster: every exact ray query of a batch of C-space obstacles in two kernels (one
// thread per query), with the primitive tests of ray_primitive_impl.h compiled for the device
// (built with --fmad=false, so every rounded value is the one the CPU computes). The host builds
// the obstacles (CSpaceObject::build) and their flat BVHs; the device answers the queries.
#include <memory>

#include "gpu/ray_caster.h"

namespace dismantle::gpu {

class CudaRayCaster : public RayCaster {
 public:
  CudaRayCaster();  // throws Error when no usable device
  ~CudaRayCaster() override;
  CudaRayCaster(const CudaRayCaster&) = delete;
  CudaRayCaster& operator=(const CudaRayCaster&) = delete;

  std::string name() const override { return "cuda"; }
  void prepare(const std::vector<cspace::MeshTopology>& topology) override;
  void cast(std::vector<CastJob>& jobs, double delta) override;
  // The box prefilter on the device too (cuda_prefilter.h), unless disabled for a comparison.
  bool prefilter(const PrefilterInput& in, std::vector<PairTask>& out, TaskContext& ctx) override;
  void setDevicePrefilter(bool on) { devicePrefilter_ = on; }

  // Seconds spent in the last cast: host BVH building, transfers and kernels.
  struct Timing {
    double bvhSeconds = 0, uploadSeconds = 0, kernelSeconds = 0, downloadSeconds = 0;
  };
  const Timing& lastTiming() const { return timing_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Timing timing_;
  bool devicePrefilter_ = true;
};

}  // namespace dismantle::gpu
