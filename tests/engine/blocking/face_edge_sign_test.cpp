// Rule 1's sign (face_edge_sign.h) against the exact predicate it shortcuts: on faces of random
// orientation, on faces in exactly axis-parallel planes (the shortcut; both windings, each axis,
// coordinates far from the origin) and zero-area faces, with star edges in the face's plane (exact
// zeros), just off it (one ulp), and at random. Grid coordinates stay away from 0: one ulp off 0 is
// a denormal, whose products underflow, and the exact predicate is exact only without underflow.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "engine/geometry/predicates_impl.h"
#include "engine/preprocess/cspace/candidate_rules_impl.h"
#include "engine/preprocess/cspace/face_edge_sign.h"
#include "test_effort.h"

using namespace dismantle;
using namespace dismantle::cspace;

namespace {

struct Counts {
  long tried = 0, zeros = 0, shortcut = 0, undecided = 0;
};

void check(const double* v0, const double* v1, const double* v2, const double* yv, const double* yn, Counts& n) {
  const FaceData fd = faceData(v0, v1, v2);
  const int expected = pred::diffDet3Sign(v0, v1, v0, v2, yv, yn);
  REQUIRE(faceEdgeSign(fd, yv, yn) == expected);
  // The filtered form (the GPU's build): the exact sign or 0, never the opposite sign; its
  // axis-parallel shortcut only where the exact one has it, with the same sign.
  const FaceData ff = faceData<false>(v0, v1, v2);
  const int filtered = faceEdgeSign<false>(ff, yv, yn);
  REQUIRE((filtered == expected || filtered == 0));
  REQUIRE((ff.axis < 0 || (ff.axis == fd.axis && ff.axisSign == fd.axisSign)));
  ++n.tried;
  n.zeros += expected == 0;
  n.shortcut += fd.axis >= 0;
  n.undecided += filtered == 0 && expected != 0;
}

}  // namespace

TEST_CASE("rule 1's face sign equals the exact determinant, axis-parallel faces included") {
  std::mt19937_64 rng(20261221);
  std::uniform_real_distribution<double> U(-1, 1);
  std::uniform_int_distribution<int> axisOf(0, 2), grid(-4, 4);
  Counts n;
  for (int s = 0; s < dismantle::test::effort(200000, 20000); ++s) {
    const double far = std::pow(10.0, grid(rng));  // coordinates from 1e-4 to 1e4
    const int kind = s % 4;                        // random, axis-parallel, zero-area, on a grid
    double p[3][3], yv[3], yn[3];
    for (auto& q : p)
      for (double& x : q) x = kind == 3 ? (8 + grid(rng) * 0.25) : far * U(rng);
    const int c = axisOf(rng);
    if (kind == 1 || kind == 3) p[1][c] = p[2][c] = p[0][c];              // an axis-parallel plane
    if (kind == 2) for (int k = 0; k < 3; ++k) p[2][k] = p[1][k];         // zero area
    for (int k = 0; k < 3; ++k) yv[k] = kind == 3 ? (8 + grid(rng) * 0.25) : far * U(rng);
    const int edge = s % 3;  // in the plane, one ulp off it, anywhere
    for (int k = 0; k < 3; ++k) yn[k] = kind == 3 ? (8 + grid(rng) * 0.25) : yv[k] + far * U(rng);
    if (edge < 2 && (kind == 1 || kind == 3)) {
      yv[c] = p[0][c];
      yn[c] = edge == 0 ? yv[c] : std::nextafter(yv[c], (s & 4) ? 1e300 : -1e300);
    }
    check(p[0], p[1], p[2], yv, yn, n);
    check(p[0], p[2], p[1], yv, yn, n);  // the other winding
  }
  MESSAGE(n.tried, " signs, ", n.zeros, " exact zeros, ", n.shortcut, " through the axis-parallel shortcut, ",
          n.undecided, " non-zero signs the filter left undecided");
  CHECK(n.zeros > n.tried / 10);
  CHECK(n.shortcut > n.tried / 3);
}

// The filtered rule 1 (solid and surface forms, candidate_rules_impl.h) keeps every candidate the
// exact rule keeps: on vertex stars whose neighbours lie in the face's plane, one ulp off it or
// anywhere, with faces in random and axis-parallel planes.
TEST_CASE("filtered rule 1 keeps every face-vertex candidate the exact rule keeps") {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> U(-1, 1);
  std::uniform_int_distribution<int> grid(-4, 4), count(1, 6);
  long solidExact = 0, solidFiltered = 0, surfaceExact = 0, surfaceFiltered = 0;
  for (int s = 0; s < dismantle::test::effort(100000, 10000); ++s) {
    double p[3][3];
    for (auto& q : p)
      for (double& x : q) x = 8 + grid(rng) * 0.25 + (s % 2 ? U(rng) : 0.0);
    if (s % 3 == 0) p[1][s % 9 / 3] = p[2][s % 9 / 3] = p[0][s % 9 / 3];  // an axis-parallel plane
    // The vertex in the plane of the face (an affine combination of its corners), its neighbours
    // in the plane, one ulp off it, or anywhere.
    const int nbrs = count(rng);
    std::vector<double> xyz;
    const double w[3] = {U(rng), U(rng), U(rng)};
    for (int k = 0; k < 3; ++k) xyz.push_back(p[0][k] + w[0] * (p[1][k] - p[0][k]) + w[1] * (p[2][k] - p[0][k]));
    std::vector<std::uint32_t> nbr;
    for (int i = 0; i < nbrs; ++i) {
      const double a = U(rng), b = U(rng);
      for (int k = 0; k < 3; ++k) {
        double x = xyz[k] + a * (p[1][k] - p[0][k]) + b * (p[2][k] - p[0][k]);
        if ((s + i) % 3 == 1) x = std::nextafter(x, U(rng) > 0 ? 1e300 : -1e300);
        if ((s + i) % 3 == 2) x += U(rng);
        xyz.push_back(x);
      }
      nbr.push_back(static_cast<std::uint32_t>(i + 1));
    }
    const FaceData fd = faceData(p[0], p[1], p[2]);
    const FaceData ff = faceData<false>(p[0], p[1], p[2]);
    const std::uint32_t end = static_cast<std::uint32_t>(nbrs);
    for (const int orient : {1, -1}) {
      const bool exact = rule1Keeps(orient, fd, xyz.data(), nbr.data(), 0, end, 0);
      const bool filtered = rule1Keeps<false>(orient, ff, xyz.data(), nbr.data(), 0, end, 0);
      REQUIRE((!exact || filtered));
      solidExact += exact;
      solidFiltered += filtered;
    }
    const bool exact = surfaceRule1Keeps(fd, xyz.data(), nbr.data(), 0, end, 0);
    const bool filtered = surfaceRule1Keeps<false>(ff, xyz.data(), nbr.data(), 0, end, 0);
    REQUIRE((!exact || filtered));
    surfaceExact += exact;
    surfaceFiltered += filtered;
  }
  MESSAGE("solid rule 1 kept ", solidExact, " (filtered ", solidFiltered, "), surface rule 1 kept ", surfaceExact,
          " (filtered ", surfaceFiltered, ")");
  CHECK(solidFiltered > solidExact);  // the filter does meet signs it cannot decide
  CHECK(solidExact > 0);
}
