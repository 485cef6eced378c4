// findSelfIntersection (issue 18): what makes a closed mesh unfit for the solid culling rules.
#include "engine/geometry/self_intersection.h"

#include <doctest/doctest.h>

#include "engine/geometry/mesh_topology.h"
#include "engine/preprocess/cspace/mesh_topology.h"
#include "tests/engine/geometry/test_shapes.h"

using namespace dismantle;
using namespace dismantle::test;

TEST_CASE("closed embedded meshes do not intersect themselves") {
  CHECK_FALSE(findSelfIntersection(boxMesh(Vec3::Zero(), Vec3(1, 2, 3), 3)).found());
  CHECK_FALSE(findSelfIntersection(icosphere(3)).found());
  CHECK_FALSE(findSelfIntersection(ringPrism(6, 2.0, 24, 1.0, 1.0)).found());
  std::mt19937 rng(3);
  for (int k = 0; k < 5; ++k) CHECK_FALSE(findSelfIntersection(randomBlob(rng, 2)).found());
}

TEST_CASE("two overlapping closed pieces in one mesh (an export that never did the boolean union)") {
  Mesh m = boxMesh(Vec3::Zero(), Vec3(2, 1, 1));
  m.append(boxMesh(Vec3(1, 0.5, 0.5), Vec3(3, 2, 2)));
  const SelfIntersection x = findSelfIntersection(m);
  CHECK(x.found());
  // Each piece alone is closed and oriented, so only this check keeps the solid rules off it.
  const cspace::MeshTopology t = cspace::buildTopology(m);
  CHECK_FALSE(t.cullable);
  CHECK(t.surfaceReason.find("intersects itself") != std::string::npos);
  // Apart, the same two pieces are a valid (two-shell) solid.
  Mesh apart = boxMesh(Vec3::Zero(), Vec3(2, 1, 1));
  apart.append(boxMesh(Vec3(3, 0, 0), Vec3(4, 1, 1)));
  CHECK_FALSE(findSelfIntersection(apart).found());
  CHECK(cspace::buildTopology(apart).cullable);
}

TEST_CASE("a vertex pushed through the opposite side of a thin plate") {
  // A thin closed slab; move one top vertex below the bottom face, as an unchecked shrinking
  // step of a collapsing shell would.
  Mesh m = weldIdenticalVertices(boxMesh(Vec3::Zero(), Vec3(4, 4, 0.1), 4), nullptr);
  CHECK_FALSE(findSelfIntersection(m).found());
  for (Vec3& v : m.vertices)
    if (v.z() > 0.05 && std::abs(v.x() - 2) < 1e-9 && std::abs(v.y() - 2) < 1e-9) v.z() = -0.2;
  CHECK(findSelfIntersection(m).found());
  CHECK_FALSE(cspace::buildTopology(m).cullable);
}

TEST_CASE("two triangles folded flat onto their common edge") {
  Mesh fold;
  fold.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1, 0), Vec3(0.4, 0.8, 0)};
  fold.triangles = {{0, 1, 2}, {1, 0, 3}};  // opposite orientation, same side of edge 01
  CHECK(findSelfIntersection(fold).found());
  Mesh flat = fold;
  flat.vertices[3] = Vec3(0.4, -0.8, 0);  // the other side: an ordinary flat pair
  CHECK_FALSE(findSelfIntersection(flat).found());
}
