#pragma once
// The CUDA backend's safety radii for mesh shrinking (engine/preprocess/safety_radius.h): one
// thread per face through the CPU's own faceSafetyRadius (safety_radius_impl.h), so the shrunk
// shapes are the CPU's bit for bit. The rounds (normals, steps, fold and inside checks) stay on
// the host: they are a fifth of the stage, and their angle weights need atan2, which the device
// does not round as glibc does.
#include <memory>
#include <mutex>

#include "engine/preprocess/safety_radius.h"

namespace dismantle::gpu {

class CudaSafetyRadii final : public SafetyRadiusKernel {
 public:
  CudaSafetyRadii();  // throws Error ("CUDA backend: ...") without a usable device
  ~CudaSafetyRadii() override;
  CudaSafetyRadii(const CudaSafetyRadii&) = delete;
  CudaSafetyRadii& operator=(const CudaSafetyRadii&) = delete;

  // Groups shrink in parallel; their calls take turns on the device (each is a few transfers and
  // one launch, and the host threads keep shrinking the other groups meanwhile).
  void radii(const SafetyRadiusView& view, double* radius, TaskContext& ctx) override;

  struct Timing {
    double seconds = 0;   // inside radii(), waiting for the device included
    std::size_t calls = 0, faces = 0;
  };
  Timing timing() const;

 private:
  struct Buffers;
  std::unique_ptr<Buffers> buffers_;
  mutable std::mutex mutex_;
  Timing timing_;
};

}  // namespace dismantle::gpu
