// Distances and intersections against slow, obviously-right oracles: dense sampling of the
// primitives (distances) and constructed configurations with known answers (intersections).
#include <doctest/doctest.h>

#include <random>

#include "engine/geometry/tri_tri_intersect.h"
#include "engine/geometry/triangle_distance.h"

using namespace dismantle;

namespace {

Vec3 randomPoint(std::mt19937& rng, double s = 1.0) {
  std::uniform_real_distribution<double> u(-s, s);
  return {u(rng), u(rng), u(rng)};
}

TriangleVerts randomTriangle(std::mt19937& rng, const Vec3& at, double s) {
  return {at + randomPoint(rng, s), at + randomPoint(rng, s), at + randomPoint(rng, s)};
}

// Points of a triangle on a barycentric grid with k steps per edge.
std::vector<Vec3> samples(const TriangleVerts& T, int k) {
  std::vector<Vec3> out;
  for (int i = 0; i <= k; ++i)
    for (int j = 0; i + j <= k; ++j)
      out.push_back(T[0] + (double(i) / k) * (T[1] - T[0]) + (double(j) / k) * (T[2] - T[0]));
  return out;
}

double maxEdge(const TriangleVerts& T) {
  return std::max({(T[1] - T[0]).norm(), (T[2] - T[1]).norm(), (T[0] - T[2]).norm()});
}

}  // namespace

TEST_CASE("point-triangle distance equals the minimum over a dense sample of the triangle") {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 300; ++trial) {
    const TriangleVerts T = randomTriangle(rng, Vec3::Zero(), 1.0);
    const Vec3 p = randomPoint(rng, 2.0);
    const double exact = std::sqrt(pointTriangleDistanceSq(p, T[0], T[1], T[2]));
    double sampled = 1e300;
    const int k = 60;
    for (const Vec3& q : samples(T, k)) sampled = std::min(sampled, (q - p).norm());
    CHECK(exact <= sampled + 1e-12);                         // never above a real distance
    CHECK(sampled - exact <= maxEdge(T) / k + 1e-12);       // and as close as the grid allows
  }
}

TEST_CASE("segment-segment distance equals the minimum over dense samples") {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 p0 = randomPoint(rng), q0 = randomPoint(rng);
    Vec3 p1 = randomPoint(rng), q1 = randomPoint(rng);
    if (trial % 10 == 0) q1 = q0 + (p1 - p0) * 0.7;  // parallel segments
    if (trial % 17 == 0) p1 = p0;                      // a point
    const double exact = std::sqrt(segmentSegmentDistanceSq(p0, p1, q0, q1));
    double sampled = 1e300;
    const int k = 400;
    for (int i = 0; i <= k; ++i) {
      const Vec3 a = p0 + (double(i) / k) * (p1 - p0);
      // Exact point–segment distance via a zero-length segment, then the other sample direction.
      sampled = std::min(sampled, std::sqrt(segmentSegmentDistanceSq(a, a, q0, q1)));
    }
    CHECK(exact <= sampled + 1e-12);
    CHECK(sampled - exact <= (p1 - p0).norm() / k + 1e-12);
  }
}

TEST_CASE("triangle-triangle distance: disjoint pairs against sampling both triangles") {
  std::mt19937 rng(3);
  int disjoint = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const TriangleVerts A = randomTriangle(rng, Vec3::Zero(), 1.0);
    const TriangleVerts B = randomTriangle(rng, randomPoint(rng, 1.5), 1.0);
    const double exact = std::sqrt(triangleTriangleDistanceSq(A, B));
    double sampled = 1e300;
    const int k = 40;
    for (const Vec3& a : samples(A, k)) sampled = std::min(sampled, std::sqrt(pointTriangleDistanceSq(a, B[0], B[1], B[2])));
    for (const Vec3& b : samples(B, k)) sampled = std::min(sampled, std::sqrt(pointTriangleDistanceSq(b, A[0], A[1], A[2])));
    CHECK(exact <= sampled + 1e-12);
    CHECK(sampled - exact <= std::max(maxEdge(A), maxEdge(B)) / k + 1e-12);
    if (exact > 0) {
      ++disjoint;
      CHECK_FALSE(trianglesIntersect(A, B));
    }
  }
  CHECK(disjoint > 50);
}

TEST_CASE("triangles through a common point intersect, triangles split by a plane do not") {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 500; ++trial) {
    const TriangleVerts A = randomTriangle(rng, Vec3::Zero(), 1.0);
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Vec3 x = A[0] + a * (A[1] - A[0]) + b * (A[2] - A[0]);
    // B has x strictly inside: x = (B0 + B1 + B2) / 3 with B0, B1 random.
    const Vec3 B0 = x + randomPoint(rng), B1 = x + randomPoint(rng);
    const TriangleVerts B{B0, B1, 3.0 * x - B0 - B1};
    CHECK(trianglesIntersect(A, B));
    CHECK(triangleTriangleDistanceSq(A, B) == 0.0);
    // Separated: move B beyond a plane with normal n that A lies entirely below.
    const Vec3 n = randomPoint(rng).normalized();
    double topA = -1e300, botB = 1e300;
    for (const Vec3& v : A) topA = std::max(topA, v.dot(n));
    for (const Vec3& v : B) botB = std::min(botB, v.dot(n));
    const double gap = 1e-3 + 0.1 * u(rng);
    TriangleVerts C = B;
    for (Vec3& v : C) v += (topA - botB + gap) * n;
    CHECK_FALSE(trianglesIntersect(A, C));
    CHECK(std::sqrt(triangleTriangleDistanceSq(A, C)) >= gap * (1 - 1e-9));
  }
}

TEST_CASE("coplanar and touching configurations") {
  const TriangleVerts A{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  CHECK(trianglesIntersect(A, {Vec3(0.2, 0.2, 0), Vec3(2, 0.2, 0), Vec3(0.2, 2, 0)}));   // overlapping
  CHECK(trianglesIntersect(A, {Vec3(0.1, 0.1, 0), Vec3(0.2, 0.1, 0), Vec3(0.1, 0.2, 0)}));  // contained
  CHECK(trianglesIntersect(A, {Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0)}));          // share a vertex
  CHECK(trianglesIntersect(A, {Vec3(0.5, 0.5, 0), Vec3(1, 1, 0), Vec3(1, 0.5, 1)}));    // touch at an edge point
  CHECK_FALSE(trianglesIntersect(A, {Vec3(0.6, 0.6, 0), Vec3(2, 0.6, 0), Vec3(0.6, 2, 0)}));  // coplanar apart
  CHECK_FALSE(trianglesIntersect(A, {Vec3(0, 0, 1e-9), Vec3(1, 0, 1e-9), Vec3(0, 1, 1e-9)}));  // parallel, 1e-9 apart
  CHECK(std::abs(std::sqrt(triangleTriangleDistanceSq(A, {Vec3(0.6, 0.6, 0), Vec3(2, 0.6, 0), Vec3(0.6, 2, 0)})) -
                 std::sqrt(0.02)) < 1e-12);
  // A vertex star: two faces sharing s, apart elsewhere, then folded onto each other.
  const Vec3 s(0, 0, 0);
  CHECK_FALSE(starPairIntersects(s, Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(-1, 0, 0), Vec3(-1, 1, 0)));
  CHECK(starPairIntersects(s, Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(1, 0.5, -0.5), Vec3(1, 0.5, 0.5)));
  CHECK(starPairIntersects(s, Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0.5, 0.1, 0), Vec3(0.5, 0.3, 0)));  // coplanar overlap
}

TEST_CASE("box distance") {
  const Aabb a{Vec3(0, 0, 0), Vec3(1, 1, 1)}, b{Vec3(2, 3, 1), Vec3(4, 4, 4)};
  CHECK(boxDistanceSq(a, b) == doctest::Approx(1 + 4));
  CHECK(boxDistanceSq(a, a) == 0);
}

TEST_CASE("bounded triangle distance is exact below the bound and at least the bound above it") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 3000; ++trial) {
    const TriangleVerts A = randomTriangle(rng, Vec3::Zero(), 1.0);
    const TriangleVerts B = randomTriangle(rng, randomPoint(rng, 2.0), 1.0);
    const double exact = triangleTriangleDistanceSq(A, B);
    const double bound = trial % 5 == 0 ? 1e300 : 4 * u(rng) * u(rng);
    const double got = triangleTriangleDistanceSqBelow(A, B, bound);
    if (exact < bound) {
      CHECK(got == exact);
    } else {
      CHECK(got >= bound);
    }
  }
}
