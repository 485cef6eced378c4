#pragma once
// The seam between the one blocking orchestration (blocking.h) and the hardware that answers its
// queries: a backend supplies a RayCaster, never a second copy of the orchestration. Every answer
// is an exact boolean or stop index (ray_primitive_impl.h), so any correct caster gives identical
// answers; CpuRayCaster is the reference the CUDA one (gpu/cuda_ray_caster.h) is tested against.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/core/task.h"
#include "engine/preprocess/cspace/blocking_rules.h"
#include "engine/preprocess/cspace/cspace_object.h"
#include "engine/preprocess/static_info.h"

namespace dismantle::cspace {

class QueryRegion;

// The open ray {r + t·d : t > 0} against C (CSpaceObject::anyHit).
struct AnyHitQuery {
  RayOrigin r;
  double d[3];
};

// The dual chain's primary motion from o along p (CSpaceObject::firstBlockedStop).
struct FirstStopQuery {
  double o[3];
  double p[3];
  int lastStop;
};

// All queries against one C-space obstacle C(A, B) of an ordered group pair, and their answers.
// The obstacle is cs, built by the orchestration, unless the caster builds obstacles itself
// (RayCaster::buildsObstacles): then cs stays empty and the caster builds C(A, B) from the groups'
// topologies (prepare), culled iff `cull`, only where `region` (if any) reaches.
struct CastJob {
  int groupA = 0, groupB = 0;
  CSpaceObject cs;
  bool cull = true;
  std::shared_ptr<const QueryRegion> region;
  std::uint64_t primitives = 0;  // the obstacle's kept primitives, set by whoever builds it
  std::vector<AnyHitQuery> anyHit;
  std::vector<FirstStopQuery> firstStop;
  std::vector<std::uint8_t> hit;  // answers: hit[i] for anyHit[i]
  std::vector<int> first;         // answers: first blocked stop for firstStop[i], -1 = none
};

// What the box prefilter reads: world boxes of the shrunk parts, the padding, and per part the
// sample directions of its singular actions (res² × 3 doubles each).
struct PrefilterInput {
  const Assembly* as = nullptr;
  const StaticInfo* info = nullptr;
  const std::vector<SampleRays>* sampleRays = nullptr;
  const std::vector<Aabb>* boxes = nullptr;
  double pad = 0;
};

class RayCaster {
 public:
  virtual ~RayCaster() = default;
  virtual std::string name() const = 0;
  // Called once per blocking stage with the shrunk representatives' topologies (indexed by group);
  // they outlive every cast call of that stage.
  virtual void prepare(const std::vector<MeshTopology>& topology) = 0;
  // Fills hit and first of every job: hit[i] == cs.anyHit(anyHit[i].r, anyHit[i].d) and
  // first[i] == cs.firstBlockedStop(o, p, delta, lastStop) for the job's obstacle cs (when the
  // caster builds it: the same answers as CSpaceObject::build(A, B, cull, .., region) would give).
  // May throw Cancelled when ctx is.
  // Called from one thread at a time (not reentrant), not always the stage's own thread.
  virtual void cast(std::vector<CastJob>& jobs, double delta, TaskContext& ctx) = 0;
  // Optionally runs the box prefilter: fills every pair with a candidate, sorted by (a, b), and
  // returns true; false leaves it to the host (the default).
  virtual bool prefilter(const PrefilterInput&, std::vector<PairTask>&, TaskContext&) { return false; }
  // True when cast() builds each job's obstacle itself (the CUDA caster builds them on the device);
  // false leaves the build to the orchestration (CSpaceObject::build on the host's cores).
  virtual bool buildsObstacles() const { return false; }
  // How many candidate C-space primitives (before culling) one cast call should cover: the
  // orchestration builds that many obstacles, hands them over and builds the next batch while
  // they are answered, so two batches are resident at a time (BlockingOptions::candidateBudget).
  virtual std::uint64_t candidateBudget() const = 0;
};

// The reference: CSpaceObject's own BVH queries, parallel over slices of queries with TBB.
// Batches stay small (a few group pairs) since the host gains nothing from batching and each
// batch's obstacles are resident memory.
class CpuRayCaster : public RayCaster {
 public:
  std::string name() const override { return "cpu"; }
  void prepare(const std::vector<MeshTopology>&) override {}
  void cast(std::vector<CastJob>& jobs, double delta, TaskContext& ctx) override;
  std::uint64_t candidateBudget() const override { return 8ull << 20; }
};

}  // namespace dismantle::cspace
