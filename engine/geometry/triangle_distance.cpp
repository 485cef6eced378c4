#include "engine/geometry/triangle_distance.h"

#include <algorithm>

#include "engine/geometry/tri_tri_intersect.h"

namespace dismantle {

double pointTriangleDistanceSq(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Closest point by Voronoi regions of the vertices, edges and face of abc.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.squaredNorm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.squaredNorm();
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  const double vb = d5 * d2 - d1 * d6;
  const double va = d3 * d6 - d5 * d4;
  const double sum = va + vb + vc;
  if (!(sum > 0)) {
    // Degenerate (collinear) triangle: its closest point lies on one of its edges.
    return std::min({segmentSegmentDistanceSq(p, p, a, b), segmentSegmentDistanceSq(p, p, b, c),
                     segmentSegmentDistanceSq(p, p, c, a)});
  }
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + (d1 / (d1 - d3)) * ab)).squaredNorm();
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + (d2 / (d2 - d6)) * ac)).squaredNorm();
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return (p - (b + w * (c - b))).squaredNorm();
  }
  const double v = vb / sum, w = vc / sum;
  return (p - (a + v * ab + w * ac)).squaredNorm();
}

double segmentSegmentDistanceSq(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 u = p1 - p0, v = q1 - q0, w = p0 - q0;
  const double a = u.squaredNorm(), b = u.dot(v), c = v.squaredNorm(), d = u.dot(w), e = v.dot(w);
  double s = 0, t = 0;
  if (a <= 0 && c <= 0) return w.squaredNorm();
  if (a <= 0) {
    t = std::clamp(e / c, 0.0, 1.0);
  } else if (c <= 0) {
    s = std::clamp(-d / a, 0.0, 1.0);
  } else {
    const double denom = a * c - b * b;  // >= 0; 0 for parallel segments
    s = denom > 0 ? std::clamp((b * e - c * d) / denom, 0.0, 1.0) : 0.0;
    t = (b * s + e) / c;
    if (t < 0) {
      t = 0;
      s = std::clamp(-d / a, 0.0, 1.0);
    } else if (t > 1) {
      t = 1;
      s = std::clamp((b - d) / a, 0.0, 1.0);
    }
  }
  return (p0 + s * u - (q0 + t * v)).squaredNorm();
}

double triangleTriangleDistanceSq(const TriangleVerts& A, const TriangleVerts& B) {
  // Triangles whose planes do not separate each other's vertices cannot meet; only the others
  // need the full intersection test (this keeps the common, nearly coplanar case cheap).
  if (!strictlyAbovePlane(A, B) && !strictlyAbovePlane(B, A) && trianglesIntersect(A, B)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    best = std::min(best, pointTriangleDistanceSq(A[i], B[0], B[1], B[2]));
    best = std::min(best, pointTriangleDistanceSq(B[i], A[0], A[1], A[2]));
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      best = std::min(best, segmentSegmentDistanceSq(A[i], A[(i + 1) % 3], B[j], B[(j + 1) % 3]));
  return best;
}

double triangleTriangleDistanceSqBelow(const TriangleVerts& A, const TriangleVerts& B, double boundSq) {
  if (!strictlyAbovePlane(A, B) && !strictlyAbovePlane(B, A) && trianglesIntersect(A, B)) return 0.0;
  const auto box = [](const Vec3& p, const Vec3& q) { return Aabb{p.cwiseMin(q), p.cwiseMax(q)}; };
  Aabb boxA, boxB, edgeA[3], edgeB[3];
  for (int i = 0; i < 3; ++i) {
    boxA.extend(A[i]);
    boxB.extend(B[i]);
    edgeA[i] = box(A[i], A[(i + 1) % 3]);
    edgeB[i] = box(B[i], B[(i + 1) % 3]);
  }
  double best = boundSq;
  for (int i = 0; i < 3; ++i) {
    if (boxDistanceSq(Aabb{A[i], A[i]}, boxB) < best) best = std::min(best, pointTriangleDistanceSq(A[i], B[0], B[1], B[2]));
    if (boxDistanceSq(Aabb{B[i], B[i]}, boxA) < best) best = std::min(best, pointTriangleDistanceSq(B[i], A[0], A[1], A[2]));
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (boxDistanceSq(edgeA[i], edgeB[j]) < best)
        best = std::min(best, segmentSegmentDistanceSq(A[i], A[(i + 1) % 3], B[j], B[(j + 1) % 3]));
  return best;
}

}  // namespace dismantle
