// Mesh shrinking (SPEC §3.2, §3.3.4, §4.1.3): the guarantees on random blobs and sample-like
// shapes, checked by brute force; the nut's hole widening as predicted (Fig. 3.9); open and
// broken meshes; σ = 0; determinism across thread counts; cancellation.
#include <doctest/doctest.h>
#include <tbb/global_control.h>

#include <numbers>
#include <random>

#include "engine/assembly/assembly.h"
#include "engine/core/error.h"
#include "engine/geometry/mesh_topology.h"
#include "engine/preprocess/shrink.h"
#include "engine/preprocess/stages.h"
#include "shrink_oracle.h"
#include "tests/engine/geometry/test_shapes.h"

using namespace dismantle;

namespace {

struct Named {
  std::string name;
  Mesh mesh;
  double minFraction = 0.25;  // of the cap, reached by the largest move
};

std::vector<Named> sampleLikeShapes() {
  return {
      {"box 1x1", test::boxMesh(Vec3(0, 0, 0), Vec3(1, 1, 1))},
      {"flat plate 6x6", test::boxMesh(Vec3(0, 0, 0), Vec3(2, 1, 0.1), 6)},
      {"hex nut", test::ringPrism(6, 1.0, 24, 0.5, 0.8)},
      {"tube", test::ringPrism(20, 1.0, 20, 0.8, 3.0)},
      // Wall 0.03 thick: the wall's faces stop each other long before σ = 0.1 of the diagonal.
      {"thin-walled tube", test::ringPrism(32, 1.0, 32, 0.97, 1.0), 0.04},
      {"icosphere", test::icosphere(3)},
  };
}

void checkInvariants(const std::string& name, const Mesh& original, double sigma, int lambda,
                     double minFraction = 0.25) {
  CAPTURE(name);
  REQUIRE(test::selfIntersections(original) == 0);
  const double cap = sigma * original.bbox().diagonal();
  NullTaskContext ctx;
  ShrinkReport rep;
  const Mesh shrunk = shrinkMesh(original, cap, lambda, ctx, &rep);
  REQUIRE(shrunk.triangles == original.triangles);
  const test::ShrinkCheck c = test::checkShrunk(original, shrunk);
  CHECK(c.outsideVertices == 0);
  CHECK(c.intersectingPairs == 0);
  CHECK(c.foldedStarPairs == 0);
  CHECK(c.maxDisplacement <= cap * (1 + 1e-12));
  CHECK(rep.maxDisplacement == c.maxDisplacement);
  CHECK(rep.closedManifold);
  // Not a do-nothing shrinker: most vertices move, and some by a sizeable part of the cap.
  CHECK(c.movedVertices >= original.vertices.size() * 3 / 4);
  CHECK(c.maxDisplacement >= minFraction * cap);
  MESSAGE(name << ": moved " << c.movedVertices << "/" << original.vertices.size() << ", max "
               << c.maxDisplacement / cap << " of the cap, reverted " << rep.revertedMoves);
}

}  // namespace

TEST_CASE("shrunk sample-like shapes stay inside, do not self-intersect, respect the cap") {
  for (const Named& s : sampleLikeShapes()) {
    checkInvariants(s.name, s.mesh, 0.02, 20, s.minFraction);
    checkInvariants(s.name + " sigma 0.1", s.mesh, 0.1, 20, s.minFraction);
  }
}

TEST_CASE("shrunk random blobs stay inside, do not self-intersect, respect the cap") {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 12; ++trial) {
    const Mesh blob = test::randomBlob(rng, trial % 3 == 0 ? 3 : 2, 0.2 + 0.05 * trial);
    checkInvariants("blob " + std::to_string(trial), blob, trial % 2 ? 0.02 : 0.08, 20);
  }
}

TEST_CASE("the nut's hole widens by the predicted amount (Fig. 3.9)") {
  // Hex nut: circumradius 1, hole a 24-gon of circumradius 0.5, thickness 0.8. Every hole vertex
  // lies on a rim: its angle-weighted normal mixes the cap face (+z, planar angle π + 2π/k) and
  // the two hole-wall quads (π/2 each, normals toward the axis at ±π/k). Moving by s along the
  // inward normal pushes it away from the axis by s·cos(π/k)/√((1 + 2/k)² + cos²(π/k)).
  // With σ small enough that the first round's safety radii (≈ 0.035 here, set by the skinny cap
  // triangles) allow the full cap, every vertex moves s = σ·diagonal in round 1 and stops.
  const int k = 24;
  const Mesh nut = test::ringPrism(6, 1.0, k, 0.5, 0.8);
  const double sigma = 0.005, cap = sigma * nut.bbox().diagonal();
  const double c = std::cos(std::numbers::pi / k);
  const double fraction = c / std::sqrt((1 + 2.0 / k) * (1 + 2.0 / k) + c * c);
  const double predicted = cap * fraction;
  NullTaskContext ctx;
  ShrinkReport rep;
  const Mesh shrunk = shrinkMesh(nut, cap, 20, ctx, &rep);
  CHECK(rep.iterationsWithMoves == 1);
  for (int j = 0; j < 2 * k; ++j) {
    const std::size_t v = 12 + j;  // hole vertices follow the 12 hex vertices
    const double before = nut.vertices[v].head<2>().norm(), after = shrunk.vertices[v].head<2>().norm();
    CHECK(after - before == doctest::Approx(predicted).epsilon(1e-9));
  }
  MESSAGE("hole radius +" << predicted << " (" << 100 * predicted / 0.5 << "% of 0.5)");

  // With the defaults (σ = 0.02, λ = 20) the hole widens measurably too, never beyond the cap.
  const double capDefault = 0.02 * nut.bbox().diagonal();
  const Mesh def = shrinkMesh(nut, capDefault, 20, ctx);
  for (int j = 0; j < 2 * k; ++j) {
    const std::size_t v = 12 + j;
    const double widen = def.vertices[v].head<2>().norm() - nut.vertices[v].head<2>().norm();
    CHECK(widen > 0.9 * fraction * capDefault);
    CHECK(widen <= capDefault);
  }
}

TEST_CASE("sigma = 0 returns the shapes unchanged") {
  std::vector<RawPart> raw(2);
  raw[0].name = "nut";
  raw[0].mesh = test::ringPrism(6, 1.0, 24, 0.5, 0.8);
  raw[1].name = "box";
  raw[1].mesh = test::boxMesh(Vec3(3, 0, 0), Vec3(4, 1, 1));
  const Assembly as = buildAssembly(raw, "memory", "memory");
  PreprocessParams params;
  params.sigma = 0;
  NullTaskContext ctx;
  const auto same = shrinkShapes(as, params, ctx);
  REQUIRE(same.size() == as.groups.size());
  for (std::size_t g = 0; g < same.size(); ++g) {
    CHECK(same[g].vertices == as.groups[g].shape.vertices);
    CHECK(same[g].triangles == as.groups[g].shape.triangles);
  }
  params.sigma = 0.02;
  const auto shrunk = shrinkShapes(as, params, ctx);
  REQUIRE(shrunk.size() == as.groups.size());
  for (std::size_t g = 0; g < shrunk.size(); ++g) CHECK(shrunk[g].vertices != as.groups[g].shape.vertices);
}

TEST_CASE("open, non-manifold, soup and misoriented meshes are reported, never crashed on") {
  RecordingTaskContext ctx;
  const Mesh box = test::boxMesh(Vec3(0, 0, 0), Vec3(1, 1, 1), 3);
  const double cap = 0.02 * box.bbox().diagonal();

  SUBCASE("open box: boundary vertices stay, the rest shrinks without new intersections") {
    Mesh open = box;
    open.triangles.resize(open.triangles.size() - 2);  // a hole in one face
    ShrinkReport rep;
    const Mesh s = shrinkMesh(open, cap, 20, ctx, &rep);
    CHECK_FALSE(rep.closedManifold);
    CHECK(rep.problem.find("boundary edge") != std::string::npos);
    const MeshTopology topo = buildTopology(open);
    std::size_t moved = 0;
    for (std::size_t v = 0; v < open.vertices.size(); ++v) {
      if (topo.irregular[v]) CHECK(s.vertices[v] == open.vertices[v]);
      moved += s.vertices[v] != open.vertices[v];
    }
    CHECK(moved > 0);
    CHECK(test::selfIntersections(s) == 0);
  }
  SUBCASE("triangle soup shrinks exactly like the indexed mesh") {
    Mesh soup;
    for (const Tri& t : box.triangles) {
      const auto b = static_cast<std::uint32_t>(soup.vertices.size());
      for (std::uint32_t k : t) soup.vertices.push_back(box.vertices[k]);
      soup.triangles.push_back({b, b + 1, b + 2});
    }
    const Mesh a = shrinkMesh(box, cap, 20, ctx), b = shrinkMesh(soup, cap, 20, ctx);
    for (std::size_t f = 0; f < box.triangles.size(); ++f)
      for (int k = 0; k < 3; ++k) CHECK(b.vertices[soup.triangles[f][k]] == a.vertices[box.triangles[f][k]]);
  }
  SUBCASE("misoriented faces: unchanged, with a problem report") {
    Mesh bad = box;
    std::swap(bad.triangles[0][1], bad.triangles[0][2]);
    ShrinkReport rep;
    const Mesh s = shrinkMesh(bad, cap, 20, ctx, &rep);
    CHECK(s.vertices == bad.vertices);
    CHECK(rep.problem.find("misoriented") != std::string::npos);
  }
  SUBCASE("non-manifold: two boxes sharing an edge, through shrinkShapes, warns") {
    Mesh two = test::boxMesh(Vec3(0, 0, 0), Vec3(1, 1, 1));
    two.append(test::boxMesh(Vec3(1, 1, 0), Vec3(2, 2, 1)));
    std::vector<RawPart> raw(1);
    raw[0].name = "edge-pair";
    raw[0].mesh = two;
    const Assembly as = buildAssembly(raw, "memory", "memory");
    const auto out = shrinkShapes(as, PreprocessParams{}, ctx);
    REQUIRE(out.size() == 1);
    CHECK(test::selfIntersections(out[0]) == test::selfIntersections(as.groups[0].shape));
    const auto w = ctx.warnings();
    REQUIRE_FALSE(w.empty());
    CHECK(w.back().find("edge-pair") != std::string::npos);
    CHECK(w.back().find("non-manifold") != std::string::npos);
  }
  SUBCASE("inward-oriented closed mesh shrinks like the outward one") {
    Mesh inv = box;
    for (Tri& t : inv.triangles) std::swap(t[1], t[2]);
    const Mesh a = shrinkMesh(box, cap, 20, ctx), b = shrinkMesh(inv, cap, 20, ctx);
    double diff = 0;
    for (std::size_t v = 0; v < a.vertices.size(); ++v) diff = std::max(diff, (a.vertices[v] - b.vertices[v]).norm());
    CHECK(diff <= 1e-12);
    CHECK(a.vertices != box.vertices);
  }
}

TEST_CASE("results do not depend on the number of threads") {
  std::mt19937 rng(7);
  const Mesh blob = test::randomBlob(rng, 4, 0.4);
  const double cap = 0.03 * blob.bbox().diagonal();
  NullTaskContext ctx;
  Mesh one, many;
  {
    tbb::global_control only(tbb::global_control::max_allowed_parallelism, 1);
    one = shrinkMesh(blob, cap, 20, ctx);
  }
  many = shrinkMesh(blob, cap, 20, ctx);
  CHECK(one.vertices == many.vertices);
  CHECK(one.vertices != blob.vertices);
}

TEST_CASE("shrinking can be cancelled") {
  RecordingTaskContext ctx;
  ctx.cancel();
  const Mesh sphere = test::icosphere(3);
  CHECK_THROWS_AS(shrinkMesh(sphere, 0.05, 20, ctx), Cancelled);
}
