#include "engine/geometry/tri_tri_intersect.h"

#include <algorithm>
#include <cmath>

namespace dismantle {
namespace {

// Orientation signs treat |det| below 1e-12 of its natural scale as 0 (coplanar / collinear), so
// that flat regions of a mesh are handled by the 2D tests instead of by rounding noise.
constexpr double kRelTol = 1e-12;

int sign3(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double det = orient3d(a, b, c, d);
  const double scale = (b - a).norm() * (c - a).norm() * (d - a).norm();
  if (std::abs(det) <= kRelTol * scale) return 0;
  return det > 0 ? 1 : -1;
}

struct P2 {
  double x, y;
};

int sign2(const P2& a, const P2& b, const P2& c) {
  const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - a.x, vy = c.y - a.y;
  const double det = ux * vy - uy * vx;
  const double scale = std::hypot(ux, uy) * std::hypot(vx, vy);
  if (std::abs(det) <= kRelTol * scale) return 0;
  return det > 0 ? 1 : -1;
}

bool inBox(const P2& p, const P2& a, const P2& b) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool segSeg2(const P2& p, const P2& q, const P2& a, const P2& b) {
  const int o1 = sign2(p, q, a), o2 = sign2(p, q, b), o3 = sign2(a, b, p), o4 = sign2(a, b, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && inBox(a, p, q)) return true;
  if (o2 == 0 && inBox(b, p, q)) return true;
  if (o3 == 0 && inBox(p, a, b)) return true;
  if (o4 == 0 && inBox(q, a, b)) return true;
  return false;
}

bool pointInTri2(const P2& p, const P2& a, const P2& b, const P2& c) {
  if (sign2(a, b, c) == 0) return false;  // degenerate triangle: callers test its edges
  const int s1 = sign2(a, b, p), s2 = sign2(b, c, p), s3 = sign2(c, a, p);
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

// Drops the coordinate along which the plane normal n is largest.
struct Projector {
  int i = 0, j = 1;
  explicit Projector(const Vec3& n) {
    const Vec3 m = n.cwiseAbs();
    const int k = (m.x() >= m.y() && m.x() >= m.z()) ? 0 : (m.y() >= m.z() ? 1 : 2);
    i = (k + 1) % 3;
    j = (k + 2) % 3;
  }
  P2 operator()(const Vec3& v) const { return {v[i], v[j]}; }
};

bool segTri2(const P2& p, const P2& q, const P2& a, const P2& b, const P2& c) {
  return pointInTri2(p, a, b, c) || pointInTri2(q, a, b, c) || segSeg2(p, q, a, b) ||
         segSeg2(p, q, b, c) || segSeg2(p, q, c, a);
}

Vec3 planeNormal(const Vec3& a, const Vec3& b, const Vec3& c) { return (b - a).cross(c - a); }

}  // namespace

double orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).cross(c - a).dot(d - a);
}

bool strictlyAbovePlane(const TriangleVerts& A, const TriangleVerts& B) {
  // sign3(A0, A1, A2, B[k]) for k = 0..2, sharing the plane normal.
  const Vec3 e1 = A[1] - A[0], e2 = A[2] - A[0];
  const Vec3 n = e1.cross(e2);
  const double len = e1.norm() * e2.norm();
  int side = 0;
  for (int k = 0; k < 3; ++k) {
    const Vec3 d = B[k] - A[0];
    const double det = n.dot(d);
    if (std::abs(det) <= kRelTol * len * d.norm()) return false;
    const int s = det > 0 ? 1 : -1;
    if (side != 0 && s != side) return false;
    side = s;
  }
  return true;
}

bool segmentIntersectsTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const int s1 = sign3(a, b, c, p), s2 = sign3(a, b, c, q);
  if (s1 * s2 > 0) return false;
  if (s1 == 0 && s2 == 0) {
    Vec3 n = planeNormal(a, b, c);
    if (n.squaredNorm() == 0) n = planeNormal(p, q, a);
    const Projector pr(n);
    return segTri2(pr(p), pr(q), pr(a), pr(b), pr(c));
  }
  // The segment's supporting line meets the plane inside the segment; it meets the triangle iff
  // it passes on the same side of all three edges.
  const int o1 = sign3(p, q, a, b), o2 = sign3(p, q, b, c), o3 = sign3(p, q, c, a);
  return (o1 >= 0 && o2 >= 0 && o3 >= 0) || (o1 <= 0 && o2 <= 0 && o3 <= 0);
}

bool trianglesIntersect(const TriangleVerts& A, const TriangleVerts& B) {
  int sa[3], sb[3];
  for (int k = 0; k < 3; ++k) {
    sa[k] = sign3(B[0], B[1], B[2], A[k]);
    sb[k] = sign3(A[0], A[1], A[2], B[k]);
  }
  const auto strictlyOneSide = [](const int s[3]) {
    return (s[0] > 0 && s[1] > 0 && s[2] > 0) || (s[0] < 0 && s[1] < 0 && s[2] < 0);
  };
  if (strictlyOneSide(sa) || strictlyOneSide(sb)) return false;
  if (sa[0] == 0 && sa[1] == 0 && sa[2] == 0) {
    Vec3 n = planeNormal(B[0], B[1], B[2]);
    if (n.squaredNorm() < planeNormal(A[0], A[1], A[2]).squaredNorm()) n = planeNormal(A[0], A[1], A[2]);
    const Projector pr(n);
    const P2 a[3] = {pr(A[0]), pr(A[1]), pr(A[2])}, b[3] = {pr(B[0]), pr(B[1]), pr(B[2])};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (segSeg2(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3])) return true;
    return pointInTri2(a[0], b[0], b[1], b[2]) || pointInTri2(b[0], a[0], a[1], a[2]);
  }
  // Non-coplanar: an endpoint of the intersection segment lies on an edge of one triangle.
  for (int i = 0; i < 3; ++i) {
    if (segmentIntersectsTriangle(A[i], A[(i + 1) % 3], B[0], B[1], B[2])) return true;
    if (segmentIntersectsTriangle(B[i], B[(i + 1) % 3], A[0], A[1], A[2])) return true;
  }
  return false;
}

bool starPairIntersects(const Vec3& s, const Vec3& f1, const Vec3& f2, const Vec3& g1, const Vec3& g2) {
  // Both triangles contain s; any further common point makes the opposite edge of one of them meet
  // the other triangle (or, coplanar, the wedges overlap, which the same edge tests see).
  return segmentIntersectsTriangle(f1, f2, s, g1, g2) || segmentIntersectsTriangle(g1, g2, s, f1, f2);
}

}  // namespace dismantle
