// Inside tests: the winding number has known values on simple solids, and the fast ray test
// agrees with the winding number everywhere, including rays that graze edges and vertices.
#include <doctest/doctest.h>

#include <random>

#include "engine/geometry/mesh_topology.h"
#include "engine/geometry/point_in_solid.h"
#include "tests/engine/geometry/test_shapes.h"

using namespace dismantle;

TEST_CASE("winding number of a box: 1 inside, 0 outside, 1/2 on a face") {
  const Mesh box = test::boxMesh(Vec3(0, 0, 0), Vec3(1, 2, 3));
  CHECK(windingNumber(box, Vec3(0.5, 1, 1.5)) == doctest::Approx(1.0));
  CHECK(windingNumber(box, Vec3(0.999, 1.999, 0.001)) == doctest::Approx(1.0));
  CHECK(windingNumber(box, Vec3(1.5, 1, 1.5)) == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(windingNumber(box, Vec3(0.5, 1, 0)) == doctest::Approx(0.5));
}

TEST_CASE("fast inside test equals the winding number on random and grid-aligned points") {
  std::mt19937 rng(20);
  std::vector<Mesh> solids = {test::boxMesh(Vec3(0, 0, 0), Vec3(1, 1, 1), 3), test::ringPrism(6, 1.0, 16, 0.5, 0.8),
                              test::icosphere(2)};
  for (int k = 0; k < 4; ++k) solids.push_back(test::randomBlob(rng, 2));
  std::uniform_real_distribution<double> u(-1.6, 1.6);
  for (const Mesh& m : solids) {
    const SolidInsideTest fast(m);
    int inside = 0;
    for (int q = 0; q < 400; ++q) {
      Vec3 p(u(rng), u(rng), u(rng));
      if (q % 4 == 0) p = (p * 3).array().round() / 3;  // on grid lines: rays hit edges of the box grid
      const double w = windingNumber(m, p);
      if (std::abs(std::abs(w) - 0.5) < 1e-6) continue;  // on the surface: no defined answer
      const bool expected = std::lround(w) != 0;
      CHECK(fast.inside(p) == expected);
      inside += expected;
    }
    CHECK(inside > 5);
  }
}

TEST_CASE("inward-oriented meshes count as solids too") {
  Mesh box = test::boxMesh(Vec3(0, 0, 0), Vec3(1, 1, 1));
  for (Tri& t : box.triangles) std::swap(t[1], t[2]);
  const SolidInsideTest fast(box);
  CHECK(fast.winding(Vec3(0.3, 0.4, 0.5)) == -1);
  CHECK(fast.inside(Vec3(0.3, 0.4, 0.5)));
  CHECK_FALSE(fast.inside(Vec3(1.3, 0.4, 0.5)));
  CHECK(signedVolume6(box) < 0);
}

TEST_CASE("topology: closed shapes, open box, bow-tie, triangle soup") {
  for (const Mesh& m : {test::boxMesh(Vec3(0, 0, 0), Vec3(1, 1, 1), 2), test::ringPrism(6, 1.0, 24, 0.5, 0.8),
                        test::icosphere(2)}) {
    const MeshTopology t = buildTopology(m);
    CHECK(t.closedManifold());
    CHECK(signedVolume6(m) > 0);
  }
  Mesh open = test::boxMesh(Vec3(0, 0, 0), Vec3(1, 1, 1));
  open.triangles.pop_back();
  open.triangles.pop_back();
  const MeshTopology to = buildTopology(open);
  CHECK(to.boundaryEdges == 4);
  std::size_t irregular = 0;
  for (auto x : to.irregular) irregular += x;
  CHECK(irregular == 4);

  // Two tetrahedra sharing one vertex: a bow-tie.
  Mesh bow;
  bow.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, -1)};
  bow.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}};
  const MeshTopology tb = buildTopology(bow);
  CHECK(tb.bowtieVertices == 1);
  CHECK(tb.irregular[0] == 1);

  // Triangle soup welds back to the indexed box.
  Mesh soup;
  const Mesh box = test::boxMesh(Vec3(0, 0, 0), Vec3(1, 1, 1));
  for (const Tri& t : box.triangles) {
    const auto b = static_cast<std::uint32_t>(soup.vertices.size());
    for (std::uint32_t k : t) soup.vertices.push_back(box.vertices[k]);
    soup.triangles.push_back({b, b + 1, b + 2});
  }
  CHECK_FALSE(buildTopology(soup).closedManifold());
  std::vector<std::uint32_t> map;
  const Mesh welded = weldIdenticalVertices(soup, &map);
  CHECK(welded.vertices.size() == 8);
  CHECK(buildTopology(welded).closedManifold());
  for (std::size_t i = 0; i < soup.vertices.size(); ++i) CHECK(welded.vertices[map[i]] == soup.vertices[i]);
}
