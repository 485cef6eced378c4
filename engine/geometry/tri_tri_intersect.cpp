#include "engine/geometry/tri_tri_intersect.h"

#include "engine/geometry/triangle_distance_impl.h"

namespace dismantle {
namespace {

geom::D3 d3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

// The tests are written once, in triangle_distance_impl.h, for the CPU and the CUDA backend.
double orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return geom::orient3d(d3(a), d3(b), d3(c), d3(d));
}

bool strictlyAbovePlane(const TriangleVerts& A, const TriangleVerts& B) {
  const geom::D3 a[3] = {d3(A[0]), d3(A[1]), d3(A[2])}, b[3] = {d3(B[0]), d3(B[1]), d3(B[2])};
  return geom::strictlyAbovePlane(a, b);
}

bool segmentIntersectsTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  return geom::segmentIntersectsTriangle(d3(p), d3(q), d3(a), d3(b), d3(c));
}

bool trianglesIntersect(const TriangleVerts& A, const TriangleVerts& B) {
  const geom::D3 a[3] = {d3(A[0]), d3(A[1]), d3(A[2])}, b[3] = {d3(B[0]), d3(B[1]), d3(B[2])};
  return geom::trianglesIntersect(a, b);
}

bool starPairIntersects(const Vec3& s, const Vec3& f1, const Vec3& f2, const Vec3& g1, const Vec3& g2) {
  // Both triangles contain s; any further common point makes the opposite edge of one of them meet
  // the other triangle (or, coplanar, the wedges overlap, which the same edge tests see).
  return segmentIntersectsTriangle(f1, f2, s, g1, g2) || segmentIntersectsTriangle(g1, g2, s, f1, f2);
}

}  // namespace dismantle
