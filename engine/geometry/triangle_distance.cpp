#include "engine/geometry/triangle_distance.h"

#include "engine/geometry/triangle_distance_impl.h"

namespace dismantle {
namespace {

geom::D3 d3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

// The functions are written once, in triangle_distance_impl.h, for the CPU and the CUDA backend.
double pointTriangleDistanceSq(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return geom::pointTriangleDistanceSq(d3(p), d3(a), d3(b), d3(c));
}

double segmentSegmentDistanceSq(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  return geom::segmentSegmentDistanceSq(d3(p0), d3(p1), d3(q0), d3(q1));
}

double triangleTriangleDistanceSq(const TriangleVerts& A, const TriangleVerts& B) {
  const geom::D3 a[3] = {d3(A[0]), d3(A[1]), d3(A[2])}, b[3] = {d3(B[0]), d3(B[1]), d3(B[2])};
  return geom::triangleTriangleDistanceSq(a, b);
}

double triangleTriangleDistanceSqBelow(const TriangleVerts& A, const TriangleVerts& B, double boundSq) {
  const geom::D3 a[3] = {d3(A[0]), d3(A[1]), d3(A[2])}, b[3] = {d3(B[0]), d3(B[1]), d3(B[2])};
  return geom::triangleTriangleDistanceSqBelow(a, b, boundSq);
}

}  // namespace dismantle
