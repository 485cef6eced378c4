#pragma once
// The seam through which a backend supplies mesh shrinking's inner loop (§4.1.3.1): the safety
// radius of every face, each round. The rounds themselves (normals, steps, fold and inside
// checks) are shrink.cpp's alone; the CPU's kernel runs faces in parallel on TBB, the CUDA
// backend's (gpu/cuda_safety_radius.cu) one thread per face, both through faceSafetyRadius.
#include "engine/core/task.h"
#include "engine/preprocess/safety_radius_impl.h"

namespace dismantle {

class SafetyRadiusKernel {
 public:
  virtual ~SafetyRadiusKernel() = default;
  // radius[f] = faceSafetyRadius(view, f) for every f < view.faceCount; view holds host
  // pointers. Called from several threads at once (shrinkShapes shrinks groups in parallel).
  // Throws Cancelled when ctx is cancelled.
  virtual void radii(const SafetyRadiusView& view, double* radius, TaskContext& ctx) = 0;
};

// The CPU reference.
SafetyRadiusKernel& cpuSafetyRadii();

}  // namespace dismantle
