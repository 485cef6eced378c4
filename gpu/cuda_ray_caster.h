#pragma once
// The CUDA ray caster: every exact ray query of a batch of C-space obstacles, one thread per
// query, with the primitive tests of ray_primitive_impl.h compiled for the device (built with
// --fmad=false, so every rounded value is the one the CPU computes). The host builds the
// obstacles (CSpaceObject::build, with their BVHs); the device walks the same trees. Two passes
// (cspace_query.cuh): filtered kernels answer what error-bounded doubles decide, exact kernels
// the few queries they leave undecided.
#include <memory>

#include "engine/preprocess/cspace/ray_caster.h"
#include "gpu/cuda_cspace_build.h"

namespace dismantle::gpu {

using cspace::AnyHitQuery;
using cspace::CastJob;
using cspace::FirstStopQuery;
using cspace::PairTask;
using cspace::PrefilterInput;

class CudaRayCaster : public cspace::RayCaster {
 public:
  CudaRayCaster();  // throws Error when no usable device
  ~CudaRayCaster() override;
  CudaRayCaster(const CudaRayCaster&) = delete;
  CudaRayCaster& operator=(const CudaRayCaster&) = delete;

  std::string name() const override { return "cuda"; }
  void prepare(const std::vector<cspace::MeshTopology>& topology) override;
  // The device answers a batch in well under a second, so cancellation is left to the
  // orchestration's polls between batches.
  void cast(std::vector<CastJob>& jobs, double delta, TaskContext& ctx) override;
  // Large batches: fewer launches and transfers. Built on the host, two batches of this size stay
  // well within the host's memory (a kept primitive costs ~28 bytes plus its BVH share, about 1 in
  // 5 is kept); built on the device, the host holds only queries, and the device's memory grows
  // with what a batch keeps (culled and pruned: 43 M primitives for all of 2CylinderEngine).
  std::uint64_t candidateBudget() const override { return deviceBuild_ ? 4ull << 30 : 64ull << 20; }
  // The box prefilter on the device too (cuda_prefilter.h), unless disabled for a comparison.
  bool prefilter(const PrefilterInput& in, std::vector<PairTask>& out, TaskContext& ctx) override;
  void setDevicePrefilter(bool on) { devicePrefilter_ = on; }
  // The C-space obstacles are built on the device (cuda_cspace_build.h) unless turned off before
  // prepare() (then the orchestration builds them on the host and they are uploaded).
  bool buildsObstacles() const override { return deviceBuild_; }
  void setDeviceBuild(bool on) { deviceBuild_ = on; }
  // At most this many kept primitives per device build (tests: forces batches to be split).
  void setPrimitiveLimit(std::uint64_t limit) { primitiveLimit_ = limit; }
  // The device build's edge scan through the Gauss-map lists (DeviceObstacleBuilder::setBucketedEdges).
  void setBucketedEdges(bool on);

  // Summed over the casts since resetTiming(): seconds building the obstacles on the device,
  // packing the queries, in transfers (host-built trees included), in the filtered kernels, and in
  // the exact pass (its kernels and transfers); how many queries each pass had.
  struct Timing {
    double buildSeconds = 0, bvhSeconds = 0, uploadSeconds = 0, kernelSeconds = 0, downloadSeconds = 0,
           exactSeconds = 0;
    std::size_t anyHitQueries = 0, firstStopQueries = 0, anyHitExact = 0, firstStopExact = 0;
    std::size_t splitBatches = 0;  // device builds that did not fit and were split
  };
  const Timing& timing() const { return timing_; }
  void resetTiming();
  // The device build's own split of buildSeconds.
  const DeviceObstacleBuilder::Timing& buildSplit() const;

 private:
  struct Impl;
  std::vector<cspace::ObstacleView> uploadHostObstacles(const std::vector<CastJob>& jobs);
  void castQueries(CastJob* jobs, std::size_t count, std::vector<cspace::ObstacleView> views, double delta);
  std::unique_ptr<Impl> impl_;
  Timing timing_;
  bool devicePrefilter_ = true;
  bool deviceBuild_ = true;
  std::uint64_t primitiveLimit_ = ~std::uint64_t{0};
};

}  // namespace dismantle::gpu
