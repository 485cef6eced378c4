#pragma once
// Move-only owner of one device allocation (ARCHITECTURE.md practice 3, like tiny-cuda-nn's
// GPUMemory): allocation and copies are checked and throw; the destructor frees and never throws
// (an error while freeing is ignored: the context is being torn down or already broken).
#include <cuda_runtime.h>

#include <cstddef>
#include <utility>
#include <vector>

#include "gpu/cuda_check.h"

namespace dismantle::gpu {

template <typename T>
class DeviceBuffer {
 public:
  DeviceBuffer() = default;
  explicit DeviceBuffer(std::size_t count) { allocate(count); }
  explicit DeviceBuffer(const std::vector<T>& host) { upload(host); }
  ~DeviceBuffer() { release(); }

  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;
  DeviceBuffer(DeviceBuffer&& o) noexcept { steal(o); }
  DeviceBuffer& operator=(DeviceBuffer&& o) noexcept {
    if (this != &o) {
      release();
      steal(o);
    }
    return *this;
  }

  // Discards the contents; keeps the allocation when it is large enough already.
  void allocate(std::size_t count) {
    if (count <= capacity_ && ptr_) {
      count_ = count;
      return;
    }
    release();
    if (count == 0) return;
    void* p = nullptr;
    DISMANTLE_CUDA_CHECK(cudaMalloc(&p, count * sizeof(T)));
    ptr_ = static_cast<T*>(p);
    count_ = capacity_ = count;
  }

  void upload(const T* host, std::size_t count) {
    allocate(count);
    if (count) DISMANTLE_CUDA_CHECK(cudaMemcpy(ptr_, host, count * sizeof(T), cudaMemcpyHostToDevice));
  }
  void upload(const std::vector<T>& host) { upload(host.data(), host.size()); }

  void download(T* host, std::size_t count) const {
    if (count > count_) throwCudaError(cudaErrorInvalidValue, "DeviceBuffer::download (too many elements)", __FILE__, __LINE__);
    if (count) DISMANTLE_CUDA_CHECK(cudaMemcpy(host, ptr_, count * sizeof(T), cudaMemcpyDeviceToHost));
  }
  std::vector<T> download() const {
    std::vector<T> host(count_);
    download(host.data(), count_);
    return host;
  }

  // Fills every byte with `byte` (tests poison outputs with it to catch unwritten elements).
  void fillBytes(int byte) {
    if (count_) DISMANTLE_CUDA_CHECK(cudaMemset(ptr_, byte, count_ * sizeof(T)));
  }

  T* data() { return ptr_; }
  const T* data() const { return ptr_; }
  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }

 private:
  void steal(DeviceBuffer& o) noexcept {
    ptr_ = std::exchange(o.ptr_, nullptr);
    count_ = std::exchange(o.count_, 0);
    capacity_ = std::exchange(o.capacity_, 0);
  }
  void release() noexcept {
    if (ptr_) (void)cudaFree(ptr_);  // never throws (practice 3)
    ptr_ = nullptr;
    count_ = capacity_ = 0;
  }

  T* ptr_ = nullptr;
  std::size_t count_ = 0;
  std::size_t capacity_ = 0;
};

}  // namespace dismantle::gpu
