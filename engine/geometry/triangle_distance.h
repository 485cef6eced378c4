#pragma once
// Exact (floating-point, not sampled) distances between points, segments and triangles, used by
// mesh shrinking (§4.1.3.1: safety radius) and contacts (§4.1.4). A triangle–triangle distance is
// 0 when the triangles intersect, else the minimum of the 6 vertex–triangle and 9 edge–edge
// distances (for disjoint triangles the minimum is always attained by one of those).
#include <Eigen/Geometry>
#include <array>

#include "engine/geometry/types.h"

namespace dismantle {

using TriangleVerts = std::array<Vec3, 3>;

// Squared distance from p to the closed triangle abc (degenerate triangles are handled as segments).
double pointTriangleDistanceSq(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// Squared distance between the closed segments p0p1 and q0q1 (zero-length segments allowed).
double segmentSegmentDistanceSq(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

// Squared distance between two closed triangles; 0 when they intersect or touch.
double triangleTriangleDistanceSq(const TriangleVerts& A, const TriangleVerts& B);

// The same distance when it is below boundSq; otherwise some value >= boundSq (sub-distances
// that box bounds show cannot go below the running minimum are skipped). For branch-and-bound
// minimum queries, whose result it leaves unchanged.
double triangleTriangleDistanceSqBelow(const TriangleVerts& A, const TriangleVerts& B, double boundSq);

// Squared distance of two boxes (0 when they overlap). Inline: it is the inner loop of every
// proximity query.
inline double boxDistanceSq(const Aabb& a, const Aabb& b) {
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double g1 = b.lo[k] - a.hi[k], g2 = a.lo[k] - b.hi[k];
    const double g = g1 > g2 ? g1 : g2;
    if (g > 0) s += g * g;
  }
  return s;
}

}  // namespace dismantle
