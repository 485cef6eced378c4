// Rule 1's sign (face_edge_sign.h) against the exact predicate it shortcuts: on faces of random
// orientation, on faces in exactly axis-parallel planes (the shortcut; both windings, each axis,
// coordinates far from the origin) and zero-area faces, with star edges in the face's plane (exact
// zeros), just off it (one ulp), and at random. Grid coordinates stay away from 0: one ulp off 0 is
// a denormal, whose products underflow, and the exact predicate is exact only without underflow.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "engine/geometry/predicates_impl.h"
#include "engine/preprocess/cspace/face_edge_sign.h"
#include "test_effort.h"

using namespace dismantle;
using namespace dismantle::cspace;

namespace {

struct Counts {
  long tried = 0, zeros = 0, shortcut = 0;
};

void check(const double* v0, const double* v1, const double* v2, const double* yv, const double* yn, Counts& n) {
  const FaceData fd = faceData(v0, v1, v2);
  const int expected = pred::diffDet3Sign(v0, v1, v0, v2, yv, yn);
  REQUIRE(faceEdgeSign(fd, yv, yn) == expected);
  ++n.tried;
  n.zeros += expected == 0;
  n.shortcut += fd.axis >= 0;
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
  MESSAGE(n.tried, " signs, ", n.zeros, " exact zeros, ", n.shortcut, " through the axis-parallel shortcut");
  CHECK(n.zeros > n.tried / 10);
  CHECK(n.shortcut > n.tried / 3);
}
