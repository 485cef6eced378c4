// The checks the sample tests rely on must be able to fail.
#include <doctest/doctest.h>

#include "mesh_checks_util.h"
#include "samples/builders/cell_solid.h"
#include "samples/builders/primitives.h"

using namespace dismantle;
using namespace dismantle::samples;

TEST_CASE("closedOrientedProblem finds holes, flips and degenerate triangles") {
  Mesh m = box(Vec3(0, 0, 0), Vec3(1, 2, 3));
  CHECK(testing::closedOrientedProblem(m) == "");
  Mesh open = m;
  open.triangles.pop_back();
  CHECK(testing::closedOrientedProblem(open) != "");
  Mesh flipped = m;
  for (Tri& t : flipped.triangles) std::swap(t[1], t[2]);
  CHECK(testing::closedOrientedProblem(flipped) != "");
  Mesh oneFlipped = m;
  std::swap(oneFlipped.triangles[0][1], oneFlipped.triangles[0][2]);
  CHECK(testing::closedOrientedProblem(oneFlipped) != "");
}

TEST_CASE("winding numbers separate inside from outside") {
  const Mesh c = cylinder(2, 0, 4, 24);
  CHECK(testing::windingNumber(c, Vec3(0, 0, 2)) == doctest::Approx(1.0));
  CHECK(testing::windingNumber(c, Vec3(3, 0, 2)) == doctest::Approx(0.0).epsilon(1e-9));
  CHECK(testing::windingNumber(c, Vec3(0, 0, 5)) == doctest::Approx(0.0).epsilon(1e-9));
}

TEST_CASE("solidsOverlap: touching is not overlap, crossing, nesting and thin overlaps are") {
  const Mesh a = box(Vec3(0, 0, 0), Vec3(10, 10, 10));
  CHECK_FALSE(testing::solidsOverlap(a, box(Vec3(10, 0, 0), Vec3(20, 10, 10)), 1e-6));  // face contact
  CHECK_FALSE(testing::solidsOverlap(a, box(Vec3(10, 10, 10), Vec3(20, 20, 20)), 1e-6));  // corner contact
  CHECK_FALSE(testing::solidsOverlap(a, box(Vec3(3, 3, 10), Vec3(6, 6, 12)), 1e-6));  // smaller face on face
  CHECK(testing::solidsOverlap(a, box(Vec3(9.9, 2, 2), Vec3(20, 8, 8)), 1e-6));      // shallow crossing
  CHECK(testing::solidsOverlap(a, box(Vec3(2, 2, 2), Vec3(4, 4, 4)), 1e-6, 256));     // nested
  CHECK(testing::solidsOverlap(a, cylinder(3, 9.99, 20, 24).translated(Vec3(5, 5, 0)), 1e-6));
  // A pin in a hole of the same polygon touches; a slightly thicker pin overlaps.
  const Mesh plate = plateWithHoles(Vec3(0, 0, 0), Vec3(20, 20, 5), {{10, 10, 3}}, 5, 24);
  CHECK_FALSE(testing::solidsOverlap(plate, cylinder(3, -2, 8, 24).translated(Vec3(10, 10, 0)), 1e-6));
  CHECK(testing::solidsOverlap(plate, cylinder(3.01, -2, 8, 24).translated(Vec3(10, 10, 0)), 1e-6));
  // Sliding a pin along its hole is free; moving it sideways is not.
  CHECK_FALSE(testing::solidsOverlap(plate, cylinder(3, -2, 8, 24).translated(Vec3(10, 10, 4)), 1e-6));
  CHECK(testing::solidsOverlap(plate, cylinder(3, -2, 8, 24).translated(Vec3(10.05, 10, 0)), 1e-6));
}
