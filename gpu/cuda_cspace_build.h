#pragma once
// C-space obstacles built on the device (issue 11: "the whole blocking stage on the GPU"): the
// Kaul–Rossignac candidates of every job of a batch, Li & McMains culling and the query region
// (the reference's own rules, candidate_rules_impl.h and culling_impl.h, in their filtered form),
// then each obstacle's BVH (Morton order, halved to leaves of 2–4), all in device memory where
// the query kernels walk them. The host only schedules: it uploads the topologies once per stage
// and per batch a small table of jobs and their regions.
//
// The primitives kept are a superset of CSpaceObject::build's (a sign the filter cannot decide
// keeps the candidate) and the tree is another one, so every query answer is the reference's
// (candidate_rules_impl.h says why); tests/gpu/blocking_equality_test.cpp checks it.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "engine/preprocess/cspace/cspace_walk_impl.h"
#include "engine/preprocess/cspace/mesh_topology.h"
#include "engine/preprocess/cspace/ray_caster.h"

namespace dismantle::gpu {

class DeviceObstacleBuilder {
 public:
  DeviceObstacleBuilder();
  ~DeviceObstacleBuilder();
  DeviceObstacleBuilder(const DeviceObstacleBuilder&) = delete;
  DeviceObstacleBuilder& operator=(const DeviceObstacleBuilder&) = delete;

  // Once per stage: every group's representative and its culling data, to device memory.
  void prepare(const std::vector<cspace::MeshTopology>& topology);
  // Builds the obstacles of jobs[0, count); returns one view per job (device pointers, valid until
  // the next build) and sets each job's `primitives`. When they keep more than maxPrimitives in
  // all, builds nothing and returns nullopt: `kept` then holds what each job keeps, so the caller
  // can split the batch into parts that fit.
  std::optional<std::vector<cspace::ObstacleView>> build(cspace::CastJob* jobs, std::size_t count,
                                                         std::uint64_t maxPrimitives, std::vector<std::uint32_t>& kept);
  // How many kept primitives one build may hold: 70 % of the device memory free now or held by
  // this builder, at kBytesPerPrimitive each: the primitive unsorted and sorted (28 B each), its
  // obstacle (4), sort keys (16) and indices (8), and up to one node (64: leaves hold 2–4).
  std::uint64_t primitiveCapacity();
  static constexpr double kBytesPerPrimitive = 2 * 28 + 4 + 16 + 8 + 64;
  // The edge–edge scan over each A edge's Gauss-map lists of B's edges (the host's candidates,
  // CSpaceObject::build) instead of every pair: the same primitives (tests/gpu/
  // blocking_equality_test.cpp), far fewer candidates tested. Off by default until measured.
  void setBucketedEdges(bool on);
  // Seconds (host clock, the device synchronised at each boundary) since the last reset: culling
  // face–vertex candidates, edge–edge candidates (their kernels, reruns included), and the trees.
  struct Timing {
    double faceVertexSeconds = 0, edgeEdgeSeconds = 0, treeSeconds = 0;
  };
  const Timing& timing() const { return timing_; }
  void resetTiming() { timing_ = {}; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Timing timing_;
};

}  // namespace dismantle::gpu
