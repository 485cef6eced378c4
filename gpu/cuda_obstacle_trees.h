#pragma once
// The hierarchies of the device's C-space build (cuda_cspace_build.h): each obstacle's kept
// primitives in Morton order of their box centres (one CUB radix sort of (obstacle, code) keys
// for the batch), then its BVH in a heap layout, leaves of 2–4, level by level.
#include <cstdint>
#include <vector>

#include "gpu/device_buffer.h"
#include "gpu/device_build_data.h"

namespace dismantle::gpu {

// Obstacles per build: fewer than 2^kJobBits (the top bits of the sort keys).
constexpr int kJobBits = 20;

// The kept primitives as the culling kernels left them, with their obstacles.
struct PrimSource {
  const CPrim* prims;
  const std::uint32_t* jobOf;
  const DevBuildJob* jobs;
  const DevTopo* topo;
};

// Per obstacle of the batch: where its primitives and nodes start, how many, its tree's depth.
struct TreeJob {
  std::uint64_t primBase = 0, prims = 0, nodeBase = 0, nodes = 0;
  int depth = 0;  // leaves at this level; node k of level L covers [i·n >> L, (i+1)·n >> L), i = k − (2^L − 1)
  int ga = 0, gb = 0;
};

class DeviceTrees {
 public:
  // Lays out one tree per obstacle j of kept[j] primitives (its groups from jobs[j]), orders the
  // primitives and builds the nodes; returns the layout. Synchronises.
  std::vector<TreeJob> build(const PrimSource& src, const std::vector<std::uint32_t>& kept,
                             const std::vector<DevBuildJob>& jobs, const DevTopo* topo);
  const CPrim* prims() const { return sorted_.data(); }
  const BvhNode* nodes() const { return nodes_.data(); }
  // Device bytes held between builds (sorted primitives, keys, indices, nodes).
  std::size_t heldBytes() const;

 private:
  DeviceBuffer<CPrim> sorted_;
  DeviceBuffer<std::uint32_t> order_, orderOut_;
  DeviceBuffer<unsigned long long> bounds_, keys_, keysOut_;
  DeviceBuffer<unsigned char> sortTemp_;
  DeviceBuffer<TreeJob> trees_;
  DeviceBuffer<BvhNode> nodes_;
};

}  // namespace dismantle::gpu
