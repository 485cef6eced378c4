// Penetration depth along a motion (engine/geometry/penetration.h): a known answer, and the
// Lipschitz walk against the brute-force oracle (uniform steps, winding numbers, every triangle)
// on random small scenes; an exact-sweep-clear motion gives exactly 0.
#include <doctest/doctest.h>

#include <random>

#include "engine/geometry/penetration.h"
#include "engine/geometry/sweep.h"
#include "test_shapes.h"
#include "test_effort.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

PenetrationQuery query(const DepthSolid& a, const Vec3& at, const DepthSolid& b, const Vec3& bt, std::vector<Vec3> legs,
                       double step) {
  PenetrationQuery q;
  q.moving = &a;
  q.movingOffset = at;
  q.still = &b;
  q.stillOffset = bt;
  q.legs = std::move(legs);
  q.step = step;
  return q;
}

}  // namespace

TEST_CASE("a box sliding past a box it overlaps by 0.5 in y passes 0.5 deep") {
  // A: [0,2]^3 moving +x; B: x 3..5, y 1.5..5, z -5..5. Points of A with y in [1.5, 2] cross B;
  // the deepest is 0.5 from B's y = 1.5 face (the x faces of B are 1 away at its middle).
  const DepthSolid a(boxMesh(Vec3(0, 0, 0), Vec3(2, 2, 2), 2), 0.05);
  const DepthSolid b(boxMesh(Vec3(3, 1.5, -5), Vec3(5, 5, 5), 2), 0.05);
  const double step = 0.01;
  const double d = maxPenetration(query(a, Vec3::Zero(), b, Vec3::Zero(), {Vec3(1, 0, 0)}, step));
  CHECK(d <= 0.5 + 1e-12);
  CHECK(d >= 0.5 - step - 0.025);
  // Moving away (−x) never meets B: exactly 0. Placed at x 3.5..5.5 and moving +y through B, A's
  // points reach B's middle in x, 1 from both x faces (B is 3.5 deep in y, 10 in z).
  CHECK(maxPenetration(query(a, Vec3::Zero(), b, Vec3::Zero(), {Vec3(-1, 0, 0)}, step)) == 0.0);
  const double side = maxPenetration(query(a, Vec3(3.5, -3, 0), b, Vec3::Zero(), {Vec3(0, 1, 0)}, step));
  CHECK(side <= 1.0 + 1e-12);
  CHECK(side >= 1.0 - step - 0.025);
}

TEST_CASE("touching faces that slide along each other do not interfere") {
  const DepthSolid a(boxMesh(Vec3(0, 0, 0), Vec3(1, 1, 1)), 0.1);
  const DepthSolid b(boxMesh(Vec3(1, -2, -2), Vec3(3, 3, 3)), 0.1);
  CHECK(maxPenetration(query(a, Vec3::Zero(), b, Vec3::Zero(), {Vec3(0, 0, 1)}, 0.05)) == 0.0);
}

TEST_CASE("the walk equals the brute-force oracle on random small scenes, and a clear exact sweep gives 0") {
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> u(-1.5, 1.5), unit(-1, 1);
  int positive = 0, clear = 0;
  const int trials = effort(40, 14);
  for (int trial = 0; trial < trials; ++trial) {
    CAPTURE(trial);
    const Mesh ma = trial % 3 == 0 ? boxMesh(Vec3(-0.5, -0.4, -0.3), Vec3(0.5, 0.4, 0.3)) : randomBlob(rng, 1, 0.3);
    const Mesh mb = trial % 2 == 0 ? icosphere(1, 0.8) : randomBlob(rng, 1, 0.4);
    const double spacing = 0.3, step = 0.04;
    const DepthSolid a(ma, spacing), b(mb, spacing);
    const Vec3 at(u(rng), u(rng), u(rng));
    std::vector<Vec3> legs;
    const int count = 1 + trial % 2;
    for (int k = 0; k < count; ++k) {
      Vec3 w(unit(rng), unit(rng), unit(rng));
      if (w.norm() < 0.2) w = Vec3(1, 0, 0);
      legs.push_back(w.normalized() * (k + 1 < count ? 1.2 : 1.0));
    }
    const PenetrationQuery q = query(a, at, b, Vec3::Zero(), legs, step);
    const double fast = maxPenetration(q);
    const double slow = maxPenetrationBruteForce(q);
    // Both sample the same feature points; the walk is certified to max(step, depth/16) below the
    // supremum over the motion, the oracle's uniform steps are within step/2 of it (1-Lipschitz).
    CHECK(fast >= slow - std::max(step, slow / 16) - 1e-12);
    CHECK(fast <= slow + step / 2 + 1e-12);
    if (!pathHits(SweepShape(ma, at), SweepShape(mb, Vec3::Zero()), legs)) {
      ++clear;
      CHECK(fast == 0.0);
      CHECK(slow == 0.0);
    }
    positive += fast > 0;
  }
  MESSAGE(positive << " scenes interfere, " << clear << " are clear");
  CHECK(positive >= 15 * trials / 40);  // the scenes exercise real overlaps ...
  CHECK(clear >= 3 * trials / 40);      // ... and clear motions
}

TEST_CASE("edge points find a crossing no vertex shows") {
  // Two long thin bars crossing like a plus sign: no vertex of either is ever inside the other.
  const Mesh bar = boxMesh(Vec3(-5, -0.5, -0.5), Vec3(5, 0.5, 0.5));
  const Mesh cross = boxMesh(Vec3(-0.5, -5, -0.5), Vec3(0.5, 5, 0.5));
  const DepthSolid vertsOnly(bar, 0), sampled(bar, 0.1), other(cross, 0.1), otherVerts(cross, 0);
  // The bar starts 3 below and moves up through the cross to infinity: 0.5 deep at the middle.
  CHECK(maxPenetration(query(vertsOnly, Vec3(0, 0, -3), otherVerts, Vec3::Zero(), {Vec3(0, 0, 1)}, 0.02)) == 0.0);
  const double d = maxPenetration(query(sampled, Vec3(0, 0, -3), other, Vec3::Zero(), {Vec3(0, 0, 1)}, 0.02));
  CHECK(d <= 0.5 + 1e-12);
  CHECK(d >= 0.5 - 0.02 - 0.05);
}
