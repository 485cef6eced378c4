// Contacts (§3.3.2, §4.1.4) equal a brute-force all-pairs, all-triangle-pairs oracle on random
// scenes with touching, nearly touching, overlapping and far parts.
#include <doctest/doctest.h>

#include <random>

#include "engine/assembly/assembly.h"
#include "engine/core/error.h"
#include "engine/geometry/triangle_distance.h"
#include "engine/preprocess/stages.h"
#include "tests/engine/geometry/test_shapes.h"
#include "test_effort.h"

using namespace dismantle;
using dismantle::test::effort;

namespace {

std::vector<std::pair<int, int>> bruteContacts(const Assembly& as, double D) {
  std::vector<std::pair<int, int>> out;
  const int n = static_cast<int>(as.parts.size());
  std::vector<Mesh> world;
  for (int i = 0; i < n; ++i) world.push_back(as.worldMesh(i));
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      bool close = false;
      for (const Tri& a : world[i].triangles) {
        for (const Tri& b : world[j].triangles) {
          const TriangleVerts A{world[i].vertices[a[0]], world[i].vertices[a[1]], world[i].vertices[a[2]]};
          const TriangleVerts B{world[j].vertices[b[0]], world[j].vertices[b[1]], world[j].vertices[b[2]]};
          if (triangleTriangleDistanceSq(A, B) < D * D) {
            close = true;
            break;
          }
        }
        if (close) break;
      }
      if (close) out.push_back({i, j});
    }
  }
  return out;
}

// Parts on a jittered row/grid: neighbours at gaps of exactly 0, just under D, just over D, or
// overlapping; a few reuse the same mesh so part groups share trees.
Assembly randomScene(std::mt19937& rng, double D) {
  std::uniform_int_distribution<int> kind(0, 4), shape(0, 3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<RawPart> raw;
  const Mesh box = test::boxMesh(Vec3(0, 0, 0), Vec3(1, 1, 1), 2);
  const Mesh ball = test::icosphere(1, 0.5, Vec3(0.5, 0.5, 0.5));
  const Mesh nut = test::ringPrism(6, 0.5, 12, 0.25, 0.4);
  double x = 0;
  const int n = 4 + static_cast<int>(rng() % 8);
  for (int i = 0; i < n; ++i) {
    RawPart p;
    p.name = "p" + std::to_string(i);
    const int s = shape(rng);
    p.mesh = s == 0 ? box : (s == 1 ? ball : (s == 2 ? nut : test::randomBlob(rng, 1, 0.2)));
    const Aabb b = p.mesh.bbox();
    const int k = kind(rng);
    const double gap = k == 0 ? 0.0 : (k == 1 ? 0.9 * D : (k == 2 ? 1.1 * D : (k == 3 ? -0.2 : 0.5 + u(rng))));
    p.t = Vec3(x + gap - b.lo.x(), (rng() % 3 == 0) ? 0.3 * u(rng) : 0.0, (rng() % 4 == 0) ? 0.2 * u(rng) : 0.0);
    x = p.t.x() + b.hi.x();
    raw.push_back(std::move(p));
    if (rng() % 3 == 0) {  // a part above the previous one
      RawPart q = raw.back();
      q.name += "up";
      q.t.y() += q.mesh.bbox().diagonal() * (0.55 + 0.5 * u(rng));
      raw.push_back(std::move(q));
    }
  }
  return buildAssembly(std::move(raw), "memory", "memory");
}

}  // namespace

TEST_CASE("contacts equal the brute-force oracle on random scenes") {
  std::mt19937 rng(99);
  int touching = 0, separate = 0;
  const int trials = effort(60, 16);
  for (int trial = 0; trial < trials; ++trial) {
    const double D = trial % 2 ? 1e-3 : 0.05;
    const Assembly as = randomScene(rng, D);
    NullTaskContext ctx;
    const auto got = computeContacts(as, D, ctx);
    const auto expected = bruteContacts(as, D);
    CHECK(got == expected);
    touching += static_cast<int>(expected.size());
    const int n = static_cast<int>(as.parts.size());
    separate += n * (n - 1) / 2 - static_cast<int>(expected.size());
    for (std::size_t k = 1; k < got.size(); ++k) CHECK(got[k - 1] < got[k]);
    for (const auto& [i, j] : got) CHECK(i < j);
  }
  CHECK(touching > 100 * trials / 60);
  CHECK(separate > 100 * trials / 60);
}

TEST_CASE("contact threshold is strict and uses the original geometry") {
  std::vector<RawPart> raw(3);
  for (int i = 0; i < 3; ++i) {
    raw[i].name = "b" + std::to_string(i);
    raw[i].mesh = test::boxMesh(Vec3(0, 0, 0), Vec3(1, 1, 1));
  }
  raw[1].t = Vec3(1.25, 0, 0);  // gap 0.25 to b0
  raw[2].t = Vec3(0, 1, 0);     // face contact with b0
  const Assembly as = buildAssembly(raw, "memory", "memory");
  NullTaskContext ctx;
  CHECK(computeContacts(as, 0.2, ctx) == std::vector<std::pair<int, int>>{{0, 2}});
  CHECK(computeContacts(as, 0.3, ctx) == std::vector<std::pair<int, int>>{{0, 1}, {0, 2}, {1, 2}});
}

TEST_CASE("contacts can be cancelled") {
  std::mt19937 rng(5);
  const Assembly as = randomScene(rng, 0.01);
  RecordingTaskContext ctx;
  ctx.cancel();
  CHECK_THROWS_AS(computeContacts(as, 0.01, ctx), Cancelled);
}
