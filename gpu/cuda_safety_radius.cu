// One thread per face, faces in the tree's order so that a warp's faces are neighbours and walk
// the same nodes (the order changes nothing but the work).
#include "gpu/cuda_safety_radius.h"

#include <chrono>

#include "gpu/cuda_check.h"
#include "gpu/device_buffer.h"
#include "gpu/device_query.h"

namespace dismantle::gpu {
namespace {

__global__ void safetyRadiusKernel(SafetyRadiusView v, double* radius) {
  const std::size_t i = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x;
  if (i >= v.faceCount) return;
  const std::uint32_t f = v.order[i];
  radius[f] = faceSafetyRadius(v, f);
}

}  // namespace

struct CudaSafetyRadii::Buffers {
  DeviceBuffer<double> positions, left, boxes, radius;
  DeviceBuffer<std::uint32_t> triangles, order;
  DeviceBuffer<FlatBvhNode> nodes;
};

CudaSafetyRadii::CudaSafetyRadii() : buffers_(std::make_unique<Buffers>()) {
  DISMANTLE_CUDA_CHECK(cudaSetDevice(cudaDevice().device));
}

CudaSafetyRadii::~CudaSafetyRadii() = default;

void CudaSafetyRadii::radii(const SafetyRadiusView& view, double* radius, TaskContext& ctx) {
  ctx.throwIfCancelled();
  if (view.faceCount == 0) return;
  const std::lock_guard lock(mutex_);
  const auto t0 = std::chrono::steady_clock::now();
  Buffers& b = *buffers_;
  b.positions.upload(view.positions, 3 * view.vertexCount);
  b.left.upload(view.left, view.vertexCount);
  b.triangles.upload(view.triangles, 3 * view.faceCount);
  b.boxes.upload(view.boxes, 6 * view.faceCount);
  b.nodes.upload(view.nodes, view.nodeCount);
  b.order.upload(view.order, view.faceCount);
  b.radius.allocate(view.faceCount);
  SafetyRadiusView d = view;
  d.positions = b.positions.data();
  d.left = b.left.data();
  d.triangles = b.triangles.data();
  d.boxes = b.boxes.data();
  d.nodes = b.nodes.data();
  d.order = b.order.data();
  constexpr unsigned kBlock = 128;
  const auto blocks = static_cast<unsigned>((view.faceCount + kBlock - 1) / kBlock);
  safetyRadiusKernel<<<blocks, kBlock>>>(d, b.radius.data());
  DISMANTLE_CUDA_CHECK_LAUNCH("safetyRadiusKernel");
  b.radius.download(radius, view.faceCount);  // synchronises; a fault in the kernel surfaces here
  timing_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++timing_.calls;
  timing_.faces += view.faceCount;
}

CudaSafetyRadii::Timing CudaSafetyRadii::timing() const {
  const std::lock_guard lock(mutex_);
  return timing_;
}

}  // namespace dismantle::gpu
