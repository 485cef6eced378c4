#include "gpu/device_query.h"

#include <cuda_runtime.h>

#include <cstdio>
#include <mutex>
#include <thread>

#include "engine/core/error.h"
#include "gpu/cuda_check.h"

namespace dismantle::gpu {
namespace {

// The oldest compute capability this build carries code for (CMAKE_CUDA_ARCHITECTURES 90:
// sm_90 machine code plus compute_90 PTX, which newer devices compile at load time).
constexpr int kMinMajor = 9;

struct Probe {
  CudaDeviceInfo info;
  std::string reason;
};

Probe probe() {
  Probe p;
  int count = 0;
  const cudaError_t e = cudaGetDeviceCount(&count);
  if (e != cudaSuccess) {
    (void)cudaGetLastError();  // clear the error state so later calls start clean
    if (e == cudaErrorInsufficientDriver || e == cudaErrorNoDevice)
      p.reason = std::string("no usable CUDA driver or device on this machine (cudaGetDeviceCount: ") +
                 cudaGetErrorString(e) + ", " + cudaGetErrorName(e) + ")";
    else
      p.reason = std::string("CUDA could not be initialised (cudaGetDeviceCount: ") + cudaGetErrorString(e) + ", " +
                 cudaGetErrorName(e) + ")";
    return p;
  }
  if (count == 0) {
    p.reason = "no CUDA device found";
    return p;
  }
  cudaDeviceProp prop{};
  const cudaError_t pe = cudaGetDeviceProperties(&prop, 0);
  if (pe != cudaSuccess) {
    p.reason = std::string("cudaGetDeviceProperties failed: ") + cudaGetErrorString(pe);
    return p;
  }
  p.info.device = 0;
  p.info.deviceCount = count;
  p.info.name = prop.name;
  p.info.major = prop.major;
  p.info.minor = prop.minor;
  p.info.multiprocessors = prop.multiProcessorCount;
  p.info.globalMemory = prop.totalGlobalMem;
  if (prop.major < kMinMajor)
    p.reason = "CUDA device " + p.info.name + " has compute capability " + std::to_string(prop.major) + "." +
               std::to_string(prop.minor) + "; this build carries code for 9.0 (Hopper) and newer";
  return p;
}

const Probe& cachedProbe() {
  static const Probe p = probe();  // thread-safe initialisation
  return p;
}

// The primary context created on a background thread. Its destructor joins the thread; it is
// constructed after the probe's first CUDA call, so it is destroyed before the runtime tears down.
class WarmUp {
 public:
  void start(int device) {
    std::call_once(once_, [&] {
      thread_ = std::thread([device] {
        if (cudaSetDevice(device) == cudaSuccess) (void)cudaFree(nullptr);  // creates the context
        (void)cudaGetLastError();  // a failure shows again, checked, at the backend's first call
      });
    });
  }
  ~WarmUp() {
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::once_flag once_;
  std::thread thread_;
};

}  // namespace

void warmUpCudaDevice() {
  const Probe& p = cachedProbe();
  if (!p.reason.empty()) return;
  static WarmUp warmUp;
  warmUp.start(p.info.device);
}

std::string cudaUnavailableReason() { return cachedProbe().reason; }

const CudaDeviceInfo& cudaDevice() {
  const Probe& p = cachedProbe();
  if (!p.reason.empty()) throw Error("CUDA backend: " + p.reason);
  return p.info;
}

std::string describeCudaDevice() {
  const Probe& p = cachedProbe();
  if (!p.reason.empty()) return p.reason;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s (sm_%d%d, %d SMs, %.1f GiB)", p.info.name.c_str(), p.info.major, p.info.minor,
                p.info.multiprocessors, static_cast<double>(p.info.globalMemory) / (1024.0 * 1024.0 * 1024.0));
  return buf;
}

}  // namespace dismantle::gpu
