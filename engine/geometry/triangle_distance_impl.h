#pragma once
// The distance and intersection tests of triangle_distance.h and tri_tri_intersect.h, written once
// over plain doubles and DISMANTLE_HD, so that the CUDA backend's safety radii (mesh shrinking,
// gpu/cuda_safety_radius.cu) are the CPU's bit for bit (SPEC §3: results identical between
// backends). Hence: every sum in one written order (no Eigen expression, whose reduction order
// may differ between the host's vectorised and the device's scalar code), square roots and
// divisions only (correctly rounded on both, nvcc with --fmad=false), no hypot. The host
// functions of triangle_distance.cpp and tri_tri_intersect.cpp are these.
#include "engine/core/hd.h"

#include <cmath>
#include <limits>

namespace dismantle::geom {

struct D3 {
  double x, y, z;
};

DISMANTLE_HD inline D3 load3(const double* p) { return {p[0], p[1], p[2]}; }
DISMANTLE_HD inline D3 operator+(const D3& a, const D3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
DISMANTLE_HD inline D3 operator-(const D3& a, const D3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
DISMANTLE_HD inline D3 operator*(double s, const D3& a) { return {s * a.x, s * a.y, s * a.z}; }
DISMANTLE_HD inline double dot(const D3& a, const D3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
DISMANTLE_HD inline D3 cross(const D3& a, const D3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
DISMANTLE_HD inline double squaredNorm(const D3& a) { return dot(a, a); }
DISMANTLE_HD inline double norm(const D3& a) { return sqrt(squaredNorm(a)); }
DISMANTLE_HD inline double coord(const D3& a, int k) { return k == 0 ? a.x : (k == 1 ? a.y : a.z); }
// std::min / std::max / std::abs / std::clamp as the standard defines them (NaN behaviour included).
DISMANTLE_HD inline double minOf(double a, double b) { return b < a ? b : a; }
DISMANTLE_HD inline double maxOf(double a, double b) { return a < b ? b : a; }
DISMANTLE_HD inline double absOf(double a) { return a < 0 ? -a : a; }
DISMANTLE_HD inline double clamp01(double v) { return v < 0.0 ? 0.0 : (1.0 < v ? 1.0 : v); }

struct Box3 {
  D3 lo, hi;
};
DISMANTLE_HD inline Box3 boxOf(const D3& p, const D3& q) {
  return {{minOf(p.x, q.x), minOf(p.y, q.y), minOf(p.z, q.z)}, {maxOf(p.x, q.x), maxOf(p.y, q.y), maxOf(p.z, q.z)}};
}
DISMANTLE_HD inline Box3 boxOf(const D3 t[3]) {
  Box3 b = boxOf(t[0], t[1]);
  b.lo = {minOf(b.lo.x, t[2].x), minOf(b.lo.y, t[2].y), minOf(b.lo.z, t[2].z)};
  b.hi = {maxOf(b.hi.x, t[2].x), maxOf(b.hi.y, t[2].y), maxOf(b.hi.z, t[2].z)};
  return b;
}
// Squared distance of two boxes (0 when they overlap), over lo[3]/hi[3] arrays.
DISMANTLE_HD inline double boxDistanceSq(const double* aLo, const double* aHi, const double* bLo, const double* bHi) {
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double g1 = bLo[k] - aHi[k], g2 = aLo[k] - bHi[k];
    const double g = g1 > g2 ? g1 : g2;
    if (g > 0) s += g * g;
  }
  return s;
}
DISMANTLE_HD inline double boxDistanceSq(const Box3& a, const Box3& b) {
  return boxDistanceSq(&a.lo.x, &a.hi.x, &b.lo.x, &b.hi.x);
}

DISMANTLE_HD inline double segmentSegmentDistanceSq(const D3& p0, const D3& p1, const D3& q0, const D3& q1) {
  const D3 u = p1 - p0, v = q1 - q0, w = p0 - q0;
  const double a = squaredNorm(u), b = dot(u, v), c = squaredNorm(v), d = dot(u, w), e = dot(v, w);
  double s = 0, t = 0;
  if (a <= 0 && c <= 0) return squaredNorm(w);
  if (a <= 0) {
    t = clamp01(e / c);
  } else if (c <= 0) {
    s = clamp01(-d / a);
  } else {
    const double denom = a * c - b * b;  // >= 0; 0 for parallel segments
    s = denom > 0 ? clamp01((b * e - c * d) / denom) : 0.0;
    t = (b * s + e) / c;
    if (t < 0) {
      t = 0;
      s = clamp01(-d / a);
    } else if (t > 1) {
      t = 1;
      s = clamp01((b - d) / a);
    }
  }
  return squaredNorm((p0 + s * u) - (q0 + t * v));
}

DISMANTLE_HD inline double pointTriangleDistanceSq(const D3& p, const D3& a, const D3& b, const D3& c) {
  // Closest point by Voronoi regions of the vertices, edges and face of abc.
  const D3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return squaredNorm(ap);
  const D3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return squaredNorm(bp);
  const D3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return squaredNorm(cp);
  const double vc = d1 * d4 - d3 * d2;
  const double vb = d5 * d2 - d1 * d6;
  const double va = d3 * d6 - d5 * d4;
  const double sum = va + vb + vc;
  if (!(sum > 0)) {
    // Degenerate (collinear) triangle: its closest point lies on one of its edges.
    return minOf(minOf(segmentSegmentDistanceSq(p, p, a, b), segmentSegmentDistanceSq(p, p, b, c)),
                 segmentSegmentDistanceSq(p, p, c, a));
  }
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return squaredNorm(p - (a + (d1 / (d1 - d3)) * ab));
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return squaredNorm(p - (a + (d2 / (d2 - d6)) * ac));
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return squaredNorm(p - (b + w * (c - b)));
  }
  const double v = vb / sum, w = vc / sum;
  return squaredNorm(p - ((a + v * ab) + w * ac));
}

// Orientation signs treat |det| below 1e-12 of its natural scale as 0 (coplanar / collinear), so
// that flat regions of a mesh are handled by the 2D tests instead of by rounding noise.
constexpr double kRelTol = 1e-12;

// Signed volume (six times the tetrahedron's): > 0 when d lies on the side of plane abc that
// (b−a)×(c−a) points to.
DISMANTLE_HD inline double orient3d(const D3& a, const D3& b, const D3& c, const D3& d) {
  return dot(cross(b - a, c - a), d - a);
}

DISMANTLE_HD inline int sign3(const D3& a, const D3& b, const D3& c, const D3& d) {
  const double det = orient3d(a, b, c, d);
  const double scale = norm(b - a) * norm(c - a) * norm(d - a);
  if (absOf(det) <= kRelTol * scale) return 0;
  return det > 0 ? 1 : -1;
}

struct P2 {
  double x, y;
};

DISMANTLE_HD inline int sign2(const P2& a, const P2& b, const P2& c) {
  const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - a.x, vy = c.y - a.y;
  const double det = ux * vy - uy * vx;
  const double scale = sqrt(ux * ux + uy * uy) * sqrt(vx * vx + vy * vy);
  if (absOf(det) <= kRelTol * scale) return 0;
  return det > 0 ? 1 : -1;
}

DISMANTLE_HD inline bool inBox(const P2& p, const P2& a, const P2& b) {
  return minOf(a.x, b.x) <= p.x && p.x <= maxOf(a.x, b.x) && minOf(a.y, b.y) <= p.y && p.y <= maxOf(a.y, b.y);
}

DISMANTLE_HD inline bool segSeg2(const P2& p, const P2& q, const P2& a, const P2& b) {
  const int o1 = sign2(p, q, a), o2 = sign2(p, q, b), o3 = sign2(a, b, p), o4 = sign2(a, b, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && inBox(a, p, q)) return true;
  if (o2 == 0 && inBox(b, p, q)) return true;
  if (o3 == 0 && inBox(p, a, b)) return true;
  if (o4 == 0 && inBox(q, a, b)) return true;
  return false;
}

DISMANTLE_HD inline bool pointInTri2(const P2& p, const P2& a, const P2& b, const P2& c) {
  if (sign2(a, b, c) == 0) return false;  // degenerate triangle: callers test its edges
  const int s1 = sign2(a, b, p), s2 = sign2(b, c, p), s3 = sign2(c, a, p);
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

// Drops the coordinate along which the plane normal n is largest.
struct Projector {
  int i = 0, j = 1;
  DISMANTLE_HD explicit Projector(const D3& n) {
    const double mx = absOf(n.x), my = absOf(n.y), mz = absOf(n.z);
    const int k = (mx >= my && mx >= mz) ? 0 : (my >= mz ? 1 : 2);
    i = (k + 1) % 3;
    j = (k + 2) % 3;
  }
  DISMANTLE_HD P2 operator()(const D3& v) const { return {coord(v, i), coord(v, j)}; }
};

DISMANTLE_HD inline bool segTri2(const P2& p, const P2& q, const P2& a, const P2& b, const P2& c) {
  return pointInTri2(p, a, b, c) || pointInTri2(q, a, b, c) || segSeg2(p, q, a, b) || segSeg2(p, q, b, c) ||
         segSeg2(p, q, c, a);
}

DISMANTLE_HD inline D3 planeNormal(const D3& a, const D3& b, const D3& c) { return cross(b - a, c - a); }

// Are all vertices of B strictly on one side of A's plane? Exactly when sign3(A0, A1, A2, B[k]) is
// the same non-zero sign for every k (the same determinant and scale, rounded in the same order).
DISMANTLE_HD inline bool strictlyAbovePlane(const D3 A[3], const D3 B[3]) {
  const D3 e1 = A[1] - A[0], e2 = A[2] - A[0];
  const D3 n = cross(e1, e2);
  const double len = norm(e1) * norm(e2);
  int side = 0;
  for (int k = 0; k < 3; ++k) {
    const D3 d = B[k] - A[0];
    const double det = dot(n, d);
    if (absOf(det) <= kRelTol * (len * norm(d))) return false;  // sign3's zero, rounded alike
    const int s = det > 0 ? 1 : -1;
    if (side != 0 && s != side) return false;
    side = s;
  }
  return true;
}

DISMANTLE_HD inline bool segmentIntersectsTriangle(const D3& p, const D3& q, const D3& a, const D3& b, const D3& c) {
  const int s1 = sign3(a, b, c, p), s2 = sign3(a, b, c, q);
  if (s1 * s2 > 0) return false;
  if (s1 == 0 && s2 == 0) {
    D3 n = planeNormal(a, b, c);
    if (squaredNorm(n) == 0) n = planeNormal(p, q, a);
    const Projector pr(n);
    return segTri2(pr(p), pr(q), pr(a), pr(b), pr(c));
  }
  // The segment's supporting line meets the plane inside the segment; it meets the triangle iff
  // it passes on the same side of all three edges.
  const int o1 = sign3(p, q, a, b), o2 = sign3(p, q, b, c), o3 = sign3(p, q, c, a);
  return (o1 >= 0 && o2 >= 0 && o3 >= 0) || (o1 <= 0 && o2 <= 0 && o3 <= 0);
}

DISMANTLE_HD inline bool trianglesIntersect(const D3 A[3], const D3 B[3]) {
  // Triangles whose planes separate each other's vertices cannot meet: the common case (nearly
  // coplanar neighbours, parallel contact faces) costs one normal and three lengths instead of six
  // sign3 (eighteen lengths). It answers what strictlyOneSide below would.
  if (strictlyAbovePlane(A, B) || strictlyAbovePlane(B, A)) return false;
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
    D3 n = planeNormal(B[0], B[1], B[2]);
    if (squaredNorm(n) < squaredNorm(planeNormal(A[0], A[1], A[2]))) n = planeNormal(A[0], A[1], A[2]);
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

DISMANTLE_HD inline double triangleTriangleDistanceSq(const D3 A[3], const D3 B[3]) {
  if (trianglesIntersect(A, B)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    best = minOf(best, pointTriangleDistanceSq(A[i], B[0], B[1], B[2]));
    best = minOf(best, pointTriangleDistanceSq(B[i], A[0], A[1], A[2]));
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      best = minOf(best, segmentSegmentDistanceSq(A[i], A[(i + 1) % 3], B[j], B[(j + 1) % 3]));
  return best;
}

// The same distance when it is below boundSq; otherwise some value >= boundSq (sub-distances that
// box bounds show cannot go below the running minimum are skipped).
DISMANTLE_HD inline double triangleTriangleDistanceSqBelow(const D3 A[3], const D3 B[3], double boundSq) {
  if (trianglesIntersect(A, B)) return 0.0;
  const Box3 boxA = boxOf(A), boxB = boxOf(B);
  Box3 edgeA[3], edgeB[3];
  for (int i = 0; i < 3; ++i) {
    edgeA[i] = boxOf(A[i], A[(i + 1) % 3]);
    edgeB[i] = boxOf(B[i], B[(i + 1) % 3]);
  }
  double best = boundSq;
  for (int i = 0; i < 3; ++i) {
    if (boxDistanceSq(Box3{A[i], A[i]}, boxB) < best) best = minOf(best, pointTriangleDistanceSq(A[i], B[0], B[1], B[2]));
    if (boxDistanceSq(Box3{B[i], B[i]}, boxA) < best) best = minOf(best, pointTriangleDistanceSq(B[i], A[0], A[1], A[2]));
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (boxDistanceSq(edgeA[i], edgeB[j]) < best)
        best = minOf(best, segmentSegmentDistanceSq(A[i], A[(i + 1) % 3], B[j], B[(j + 1) % 3]));
  return best;
}

}  // namespace dismantle::geom
