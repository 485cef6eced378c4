#pragma once
// The one CUDA error header (ARCHITECTURE.md practice 2): every runtime call and every kernel
// launch is checked, and a failure becomes a dismantle::Error naming the file, line, call and
// CUDA's own message, so the CLI prints it as is (SPEC §8) instead of producing wrong results.
#include <cuda_runtime.h>

#include <string>

#include "engine/core/error.h"

namespace dismantle::gpu {

// "gpu/blocking_kernels.cu:42: cudaMalloc(&p, n) failed: out of memory (cudaErrorMemoryAllocation)"
[[noreturn]] inline void throwCudaError(cudaError_t e, const char* what, const char* file, int line) {
  throw Error(std::string(file) + ":" + std::to_string(line) + ": " + what + " failed: " + cudaGetErrorString(e) +
              " (" + cudaGetErrorName(e) + ")");
}

}  // namespace dismantle::gpu

// Checks one CUDA runtime call; throws dismantle::Error on failure.
#define DISMANTLE_CUDA_CHECK(call)                                                 \
  do {                                                                             \
    const cudaError_t dismantle_cuda_e_ = (call);                                  \
    if (dismantle_cuda_e_ != cudaSuccess)                                          \
      ::dismantle::gpu::throwCudaError(dismantle_cuda_e_, #call, __FILE__, __LINE__); \
  } while (0)

// Checks the launch just made (bad configuration, no kernel image for this device ...). Errors
// that happen while the kernel runs surface at the next synchronising call, which is checked too.
#define DISMANTLE_CUDA_CHECK_LAUNCH(kernelName)                                    \
  do {                                                                             \
    const cudaError_t dismantle_cuda_e_ = cudaGetLastError();                      \
    if (dismantle_cuda_e_ != cudaSuccess)                                          \
      ::dismantle::gpu::throwCudaError(dismantle_cuda_e_, "launch of " kernelName, __FILE__, __LINE__); \
  } while (0)
