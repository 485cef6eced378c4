// Exact translational sweeps: against a separating-axis oracle on random oriented boxes, the culled
// version against the brute-force one on random triangle soups, and exact touching cases.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <random>

#include "engine/geometry/sweep.h"

using namespace dismantle;

namespace {

// Closed box of half sizes h, rotated by R, centred at c, as 12 triangles (outward).
Mesh boxMesh(const Vec3& h, const Mat3& R = Mat3::Identity(), const Vec3& c = Vec3::Zero()) {
  Mesh m;
  for (int k = 0; k < 8; ++k) {
    const Vec3 s((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
    m.vertices.push_back(c + R * s.cwiseProduct(h));
  }
  const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& q : f) {
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
  }
  return m;
}

struct Obb {
  Vec3 c, h;
  Mat3 R;
};

// Separating axis theorem, swept: the set of t where the boxes overlap is an interval; true iff it
// meets [0, tmax]. Random inputs, so touching configurations have probability zero.
bool satSweep(const Obb& a, const Obb& b, const Vec3& w, double tmax) {
  std::vector<Vec3> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(a.R.col(i));
    axes.push_back(b.R.col(i));
    for (int j = 0; j < 3; ++j) {
      const Vec3 x = a.R.col(i).cross(b.R.col(j));
      if (x.norm() > 1e-9) axes.push_back(x.normalized());
    }
  }
  double lo = 0, hi = tmax;
  for (const Vec3& n : axes) {
    const double ra = (a.R.transpose() * n).cwiseAbs().dot(a.h), rb = (b.R.transpose() * n).cwiseAbs().dot(b.h);
    const double ca = a.c.dot(n), cb = b.c.dot(n), wn = w.dot(n);
    // |ca + t·wn − cb| ≤ ra + rb
    const double l = cb - ca - ra - rb, u = cb - ca + ra + rb;
    if (wn == 0) {
      if (l > 0 || u < 0) return false;
      continue;
    }
    double t0 = l / wn, t1 = u / wn;
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

Mat3 randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

}  // namespace

TEST_CASE("swept oriented boxes agree with the separating-axis oracle") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), s(0.1, 0.6);
  int hits = 0, checked = 0;
  for (int it = 0; it < 600; ++it) {
    Obb a{Vec3(u(rng), u(rng), u(rng)), Vec3(s(rng), s(rng), s(rng)), randomRotation(rng)};
    Obb b{Vec3(u(rng), u(rng), u(rng)) * 2.0, Vec3(s(rng), s(rng), s(rng)), randomRotation(rng)};
    if (satSweep(a, b, Vec3::Zero(), 0)) continue;  // start apart
    const SweepShape sa(boxMesh(a.h, a.R), a.c), sb(boxMesh(b.h, b.R), b.c);
    const Vec3 w(u(rng) * 3, u(rng) * 3, u(rng) * 3);
    const bool ray = sweepHits(sa, sb, w, SweepExtent::Ray);
    CHECK(ray == satSweep(a, b, w, 1e300));
    // A segment is only comparable when the end position is apart too (surfaces, not volumes).
    const Obb end{a.c + w, a.h, a.R};
    if (!satSweep(end, b, Vec3::Zero(), 0)) CHECK(sweepHits(sa, sb, w, SweepExtent::Segment) == satSweep(a, b, w, 1.0));
    hits += ray;
    ++checked;
  }
  CHECK(checked > 300);
  CHECK(hits > 30);  // both outcomes well represented
  CHECK(checked - hits > 30);
}

TEST_CASE("culled sweep equals brute force on random triangle soups") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  auto soup = [&](int n, const Vec3& c) {
    Mesh m;
    for (int k = 0; k < n; ++k) {
      const Vec3 base = c + Vec3(u(rng), u(rng), u(rng));
      for (int v = 0; v < 3; ++v) m.vertices.push_back(base + 0.4 * Vec3(u(rng), u(rng), u(rng)));
      m.triangles.push_back({std::uint32_t(3 * k), std::uint32_t(3 * k + 1), std::uint32_t(3 * k + 2)});
    }
    return m;
  };
  int hits = 0;
  for (int it = 0; it < 150; ++it) {
    const SweepShape a(soup(25, Vec3::Zero()), Vec3::Zero()), b(soup(25, Vec3(2.5, 0, 0)), Vec3(u(rng), u(rng), 0));
    const Vec3 w(1.5 + u(rng), 0.8 * u(rng), 0.8 * u(rng));
    for (SweepExtent e : {SweepExtent::Segment, SweepExtent::Ray}) {
      const bool fast = sweepHits(a, b, w, e);
      CHECK(fast == sweepHitsBruteForce(a, b, w, e));
      hits += fast;
    }
  }
  CHECK(hits > 20);
  CHECK(hits < 280);
}

TEST_CASE("exact touching: contact at the very end of a segment is a hit, a hair short is not") {
  const SweepShape a(boxMesh(Vec3(0.5, 0.5, 0.5)), Vec3::Zero());
  const SweepShape b(boxMesh(Vec3(0.5, 0.3, 0.3)), Vec3(2.0, 0.1, 0.05));  // gap of exactly 1 along x
  CHECK(sweepHits(a, b, Vec3(1, 0, 0), SweepExtent::Segment));
  CHECK_FALSE(sweepHits(a, b, Vec3(std::nextafter(1.0, 0.0), 0, 0), SweepExtent::Segment));
  CHECK(sweepHits(a, b, Vec3(1e-3, 0, 0), SweepExtent::Ray));
  CHECK_FALSE(sweepHits(a, b, Vec3(-1, 0, 0), SweepExtent::Ray));
  const auto t = firstContact(a, b, Vec3(0.25, 0, 0), SweepExtent::Ray);
  REQUIRE(t);
  CHECK(*t == doctest::Approx(4.0));
  CHECK_FALSE(firstContact(a, b, Vec3(0.5, 0, 0), SweepExtent::Segment));
}

TEST_CASE("touching counts as a hit (closed sets), a hair of clearance is free") {
  const SweepShape floor(boxMesh(Vec3(5, 5, 0.5)), Vec3(0, 0, -0.5));  // top face z = 0
  const SweepShape resting(boxMesh(Vec3(0.5, 0.5, 0.5)), Vec3(0, 0, 0.5));  // bottom face z = 0
  CHECK(sweepHits(resting, floor, Vec3(0, 0, 1), SweepExtent::Ray));
  CHECK(sweepHits(resting, floor, Vec3(1, 0.3, 0), SweepExtent::Ray));
  const SweepShape above(boxMesh(Vec3(0.5, 0.5, 0.5)), Vec3(0, 0, 0.5 + 1e-9));
  CHECK_FALSE(sweepHits(above, floor, Vec3(1, 0.3, 0), SweepExtent::Ray));
  CHECK_FALSE(sweepHits(above, floor, Vec3(0, 0, 1), SweepExtent::Ray));
  CHECK(sweepHits(above, floor, Vec3(1, 0, -0.01), SweepExtent::Ray));
}

TEST_CASE("a polyline path goes around an obstacle that blocks the straight way") {
  // A peg under a roof: straight up is blocked, sideways then up is free.
  const SweepShape peg(boxMesh(Vec3(0.2, 0.2, 0.5)), Vec3(0, 0, 0.5));
  const SweepShape roof(boxMesh(Vec3(1, 1, 0.1)), Vec3(0, 0, 2));
  CHECK(pathHits(peg, roof, {Vec3(0, 0, 1)}));
  CHECK_FALSE(pathHits(peg, roof, {Vec3(2, 0, 0), Vec3(0, 0, 1)}));
  CHECK(pathHits(peg, roof, {Vec3(0.5, 0, 0), Vec3(0, 0, 1)}));  // not far enough sideways
  CHECK(pathHits(peg, roof, {Vec3(0, 0, 3)}));                   // a leg through the roof
}

TEST_CASE("a rotated bolt in a hole: along its own axis free, off-axis blocked") {
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 axis = R.col(2);
  const SweepShape bolt(boxMesh(Vec3(0.1, 0.1, 1.0), R), Vec3::Zero());
  // Four walls around the bolt (a square hole with 0.02 clearance), rotated with it.
  for (int side = 0; side < 4; ++side) {
    const Vec3 dir = R * Vec3(side == 0 ? 1 : side == 1 ? -1 : 0, side == 2 ? 1 : side == 3 ? -1 : 0, 0);
    const SweepShape wall(boxMesh(Vec3(0.3, 0.3, 0.5), R), dir * (0.12 + 0.3));
    CHECK_FALSE(sweepHits(bolt, wall, axis, SweepExtent::Ray));
    CHECK_FALSE(sweepHits(bolt, wall, -axis, SweepExtent::Ray));
    CHECK(sweepHits(bolt, wall, dir, SweepExtent::Ray));
  }
}
