#pragma once
// Exact translational sweep tests between triangle meshes (§3.4.1.3 extended motions, plan replay).
//
// A moving mesh A is translated by t·w, t ∈ [0,1] (a segment) or t ∈ [0,∞) (a ray to infinity),
// against a still mesh B. The sweep hits iff, at some t, a surface feature of A touches or crosses
// one of B: a vertex of A against a face of B, a vertex of B against a face of A (moving by −w),
// or an edge of A against an edge of B (the edge's swept parallelogram). For closed solids this
// catches every penetration of a motion that ends at infinity (A must cross B's surface to get out).
//
// Every predicate is a sign of a sum of triple products of coordinate differences of the input
// doubles, decided by a floating-point filter and, when the filter cannot tell, by exact expansion
// arithmetic: no epsilon, so the answer is the same on every machine. Touching counts as a hit
// (closed sets, conservative: a resting contact blocks). Feature pairs that are parallel by
// construction (a vertex moving inside the plane of a face, an edge sliding in the plane of its
// swept parallelogram) are skipped; any contact there also shows as a non-parallel pair.
#include <optional>
#include <vector>

#include "engine/geometry/mesh.h"

namespace dismantle {

enum class SweepExtent { Segment, Ray };

// A mesh placed in world coordinates (vertex + offset, rounded once) with its unique edges and
// bounding box, prepared once and reused for many sweeps.
class SweepShape {
 public:
  SweepShape() = default;
  SweepShape(const Mesh& mesh, const Vec3& offset);

  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<Tri>& triangles() const { return triangles_; }
  const std::vector<std::array<std::uint32_t, 2>>& edges() const { return edges_; }
  const Aabb& box() const { return box_; }
  // The same shape moved by t (rounded once per vertex); the start of a later leg of a polyline.
  SweepShape translated(const Vec3& t) const;

 private:
  std::vector<Vec3> vertices_;
  std::vector<Tri> triangles_;
  std::vector<std::array<std::uint32_t, 2>> edges_;
  Aabb box_;
};

// True iff moving `moving` by t·w (t over the extent) touches or crosses `still`. w must be
// non-zero and finite. Culls by the swept bounding boxes, then by a grid in the plane ⊥ w.
bool sweepHits(const SweepShape& moving, const SweepShape& still, const Vec3& w, SweepExtent extent);

// A removal path: legs[0..m−1] are translations done one after another; the last one goes on to
// infinity (SPEC §2: every action's last translation goes to infinity). True iff any leg hits.
bool pathHits(const SweepShape& moving, const SweepShape& still, const std::vector<Vec3>& legs);

// The smallest parameter t ≥ 0 of t·w at which the sweep first
// touches `still`, or nullopt if it never does within the extent. Computed in double precision
// (for distances such as a dual chain's first blocked stop); whether there is a contact at all
// agrees with sweepHits except within rounding of a touching configuration.
std::optional<double> firstContact(const SweepShape& moving, const SweepShape& still, const Vec3& w,
                                   SweepExtent extent);

// Slow, obviously-right reference: every vertex–face pair both ways and every edge–edge pair,
// no culling. For tests of the culled version.
bool sweepHitsBruteForce(const SweepShape& moving, const SweepShape& still, const Vec3& w, SweepExtent extent);

}  // namespace dismantle
