#pragma once
// Which CUDA device the backend uses and whether it can run at all. On a machine without an
// NVIDIA driver cudaGetDeviceCount returns cudaErrorInsufficientDriver (35): the backend stays
// registered, unavailableReason says why, and `--backend auto` falls back to the CPU reference.
#include <cstddef>
#include <string>

namespace dismantle::gpu {

struct CudaDeviceInfo {
  int device = 0;           // the device index used (0)
  int deviceCount = 0;
  std::string name;         // "NVIDIA H100 80GB HBM3"
  int major = 0, minor = 0;  // compute capability
  int multiprocessors = 0;
  std::size_t globalMemory = 0;  // bytes
};

// Empty when a usable device exists, else a sentence saying why not ("no CUDA driver ...").
// Queried once per process (thread-safe), so it is cheap to call from chooseBackend.
std::string cudaUnavailableReason();

// Starts creating the device's context on a background thread, once per process, so that it
// overlaps reading the model and the first host work instead of delaying the first GPU call
// (0.2–0.4 s on the device machine). A no-op without a usable device.
void warmUpCudaDevice();

// The device in use; throws dismantle::Error with the reason when there is none.
const CudaDeviceInfo& cudaDevice();

// "NVIDIA H100 80GB HBM3 (sm_90, 132 SMs, 79.1 GiB)" or the unavailable reason.
std::string describeCudaDevice();

}  // namespace dismantle::gpu
