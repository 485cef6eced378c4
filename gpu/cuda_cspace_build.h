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
#include <cstdint>
#include <memory>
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
  // Builds every job's obstacle; returns one view per job (device pointers, valid until the next
  // build) and sets each job's `primitives`.
  std::vector<cspace::ObstacleView> build(std::vector<cspace::CastJob>& jobs);
  // Device pointer to group g's vertices (3 doubles each), and its max |coordinate|.
  const double* vertices(int g) const;
  double scale(int g) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dismantle::gpu
