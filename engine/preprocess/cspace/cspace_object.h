#pragma once
// The polyhedral C-space obstacle C(A,B) = B ⊕ (−A) of two group representatives (§3.3.5.1,
// §4.1.5.1): the Kaul–Rossignac candidate primitives — face(B)+vertex(−A), vertex(B)+face(−A)
// and edge(B)⊕edge(−A) parallelograms (two triangles each) — culled by Li & McMains rules 1–3
// with exact predicates, and a bounding-volume hierarchy for ray queries. Translation invariant:
// built once per group pair, evaluated for every part pair from o = t_A − t_B.
#include <cstdint>
#include <vector>

#include "engine/preprocess/cspace/cspace_walk_impl.h"
#include "engine/preprocess/cspace/mesh_topology.h"

namespace dismantle {
class ObstacleAllowance;
}

namespace dismantle::cspace {

class QueryRegion;

struct CullStats {
  std::uint64_t candidateTriangles = 0;  // face–vertex candidates, both kinds
  std::uint64_t keptTriangles = 0;
  std::uint64_t candidateQuads = 0;      // edge–edge candidates
  std::uint64_t keptQuads = 0;
  // Candidates the exact rules were evaluated on (what the Gauss-map buckets did not rule out).
  std::uint64_t testedTriangles = 0;
  std::uint64_t testedQuads = 0;
  // Candidates the query region ruled out (QueryRegion): whole bucket groups and chunks before
  // any rule (counted once per bucket list they are skipped in), single quads before rule 2 and
  // single triangles that passed rule 1.
  std::uint64_t prunedTriangles = 0;
  std::uint64_t prunedQuads = 0;

  CullStats& operator+=(const CullStats& o) {
    candidateTriangles += o.candidateTriangles;
    keptTriangles += o.keptTriangles;
    candidateQuads += o.candidateQuads;
    keptQuads += o.keptQuads;
    testedTriangles += o.testedTriangles;
    testedQuads += o.testedQuads;
    prunedTriangles += o.prunedTriangles;
    prunedQuads += o.prunedQuads;
    return *this;
  }
};

class CSpaceObject {
 public:
  // cull = false keeps every non-degenerate candidate (the reference for the culling test).
  // buckets = false applies the same rules to every candidate (the reference for the Gauss-map
  // prefilter: both must keep exactly the same primitives). With a region, only the primitives
  // whose box it may meet are built (query_region.h): the same answers to the region's queries.
  // With an allowance, every scan slice charges what it kept, and the build throws
  // ObstacleAllowanceExceeded once the allowance is spent (memory_limit.h).
  static CSpaceObject build(const MeshTopology& a, const MeshTopology& b, bool cull, CullStats* stats = nullptr,
                            bool buckets = true, const QueryRegion* region = nullptr,
                            ObstacleAllowance* allowance = nullptr);

  std::size_t primitiveCount() const { return prims_.size(); }
  // In BVH leaf order: leaf nodes() name ranges of this array.
  const std::vector<CPrim>& primitives() const { return prims_; }
  // The hierarchy the queries walk (root 0; empty without primitives). The CUDA backend walks
  // the same tree, so both backends do the same work per query.
  const std::vector<BvhNode>& nodes() const { return nodes_; }
  // Max |coordinate| of both representatives (what the box padding of a query scales with).
  double scale() const { return scale_; }
  // What the walks (cspace_walk_impl.h) read.
  ObstacleView view() const;
  TriPoints points(const CPrim& p) const;

  // The open ray {r + t·d : t > 0} meets C (any primitive).
  bool anyHit(const RayOrigin& r, const double* d) const;

  // Smallest k in [1, lastStop] such that {o + t·p : 0 < t <= stopDistance(k)} meets C;
  // -1 when there is none (first contact beyond the last stop, or no contact at all).
  int firstBlockedStop(const double* o, const double* p, double delta, int lastStop) const;

  // The rays {o + t·dirs[j] : t > 0} for every bit j of `want` (j < 64), in one traversal:
  // bit j of the result iff anyHit for that ray.
  std::uint64_t sampleHits(const double* o, const double* dirs, std::uint64_t want) const;

 private:
  void buildBvh();

  const MeshTopology* a_ = nullptr;
  const MeshTopology* b_ = nullptr;
  std::vector<CPrim> prims_;
  std::vector<BvhNode> nodes_;
  double scale_ = 0;  // max |coordinate| of both meshes (for conservative box padding)
};

}  // namespace dismantle::cspace
