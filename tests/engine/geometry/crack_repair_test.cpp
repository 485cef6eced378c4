#include "engine/geometry/crack_repair.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <set>

#include "engine/geometry/mesh_topology.h"
#include "engine/preprocess/cspace/mesh_topology.h"
#include "tests/engine/geometry/test_shapes.h"

using namespace dismantle;

namespace {

// A box whose six faces are tessellated on their own, as STEP exporters do: face f is an
// n[f] x n[f] grid with its own vertex copies, each copy moved by up to `jitter` (cracks), and
// faces of different n meet at T-junctions.
Mesh patchedBox(const Vec3& lo, const Vec3& hi, const int n[6], double jitter, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(-1, 1);
  Mesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int f = 2 * axis + side, k = n[f];
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const auto base = static_cast<std::uint32_t>(m.vertices.size());
      for (int i = 0; i <= k; ++i)
        for (int j = 0; j <= k; ++j) {
          Vec3 p;
          p[axis] = side ? hi[axis] : lo[axis];
          p[u] = lo[u] + (hi[u] - lo[u]) * i / k;
          p[v] = lo[v] + (hi[v] - lo[v]) * j / k;
          m.vertices.push_back(p + jitter * Vec3(U(rng), U(rng), U(rng)) / std::sqrt(3.0));
        }
      auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(i * (k + 1) + j); };
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
          const std::uint32_t q[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
          test::appendBoxQuad(m, q, side);
        }
    }
  return m;
}

bool verticesFromInput(const Mesh& out, const Mesh& in) {
  std::set<std::tuple<double, double, double>> pts;
  for (const Vec3& p : in.vertices) pts.emplace(p.x(), p.y(), p.z());
  for (const Vec3& p : out.vertices)
    if (!pts.count({p.x(), p.y(), p.z()})) return false;
  return true;
}

}  // namespace

TEST_CASE("cracks and T-junctions of per-face tessellations are closed within the tolerance") {
  std::mt19937_64 rng(17);
  std::uniform_int_distribution<int> N(1, 3);
  std::uniform_real_distribution<double> U(0.5, 3);
  int closed = 0, open = 0;
  for (int s = 0; s < 30; ++s) {
    int n[6];
    for (int& k : n) k = s % 3 == 0 ? 2 : N(rng) * (s % 2 ? 1 : 2);  // equal grids, or T-junctions
    const Vec3 lo(U(rng) - 2, U(rng) - 2, U(rng) - 2), hi = lo + Vec3(U(rng), U(rng), U(rng));
    const double tol = 1e-3 * (hi - lo).norm();
    const Mesh cracked = patchedBox(lo, hi, n, s % 5 == 0 ? 0.0 : 0.3 * tol, rng);
    // (equal grids without jitter are closed by welding identical vertices alone)
    const bool cracks = buildTopology(weldIdenticalVertices(cracked, nullptr)).boundaryEdges > 0;
    open += cracks;
    CrackRepairReport rep;
    const Mesh out = closeCracks(cracked, tol, &rep);
    CHECK(rep.applied == cracks);
    CHECK(rep.boundaryEdgesAfter == 0);
    const MeshTopology t = buildTopology(weldIdenticalVertices(out, nullptr));
    CHECK_MESSAGE(t.closedManifold(), "scene " << s);
    closed += t.closedManifold();
    CHECK(cspace::buildTopology(out).cullable);
    // nothing new: every vertex is one of the input's, and the solid is the box (up to the jitter)
    CHECK(verticesFromInput(out, cracked));
    const Vec3 size = hi - lo;
    CHECK(signedVolume6(out) / 6 == doctest::Approx(size.prod()).epsilon(1e-2));
  }
  CHECK(closed == 30);
  CHECK(open >= 25);
}

TEST_CASE("a real hole stays open, and tolerance 0 changes nothing") {
  std::mt19937_64 rng(3);
  const int n[6] = {2, 2, 2, 2, 2, 2};
  Mesh box = patchedBox(Vec3::Zero(), Vec3(1, 1, 1), n, 0.0, rng);
  box.triangles.erase(box.triangles.begin(), box.triangles.begin() + 8);  // face -x gone
  CrackRepairReport rep;
  const Mesh out = closeCracks(box, 1e-3, &rep);
  CHECK(rep.boundaryEdgesAfter >= 8);  // the hole's rim (4 sides x 2 segments)
  CHECK_FALSE(buildTopology(out).closedManifold());
  CHECK(verticesFromInput(out, box));
  const Mesh same = closeCracks(box, 0.0, &rep);
  CHECK_FALSE(rep.applied);
  CHECK(same.vertices == box.vertices);
  CHECK(same.triangles == box.triangles);
}

TEST_CASE("welding never collapses an edge shorter than the tolerance") {
  // a thin sliver strip: the rim's neighbours along the strip are closer than the tolerance
  Mesh m;
  for (int i = 0; i <= 10; ++i) {
    m.vertices.push_back(Vec3(i * 1e-4, 0, 0));
    m.vertices.push_back(Vec3(i * 1e-4, 1, 0));
  }
  for (std::uint32_t i = 0; i < 10; ++i) {
    m.triangles.push_back({2 * i, 2 * i + 2, 2 * i + 1});
    m.triangles.push_back({2 * i + 1, 2 * i + 2, 2 * i + 3});
  }
  CrackRepairReport rep;
  const Mesh out = closeCracks(m, 1e-3, &rep);
  CHECK(rep.weldedVertices == 0);
  CHECK(out.triangles.size() == m.triangles.size());
}

TEST_CASE("a hole of one missing triangle is filled with the reversed loop, a large opening is not") {
  std::mt19937_64 rng(8);
  const int n[6] = {10, 10, 10, 10, 10, 10};  // small triangles: a small hole
  Mesh box = weldIdenticalVertices(patchedBox(Vec3::Zero(), Vec3(1, 1, 1), n, 0.0, rng), nullptr);
  box.triangles.erase(box.triangles.begin() + 5);
  CrackRepairReport rep;
  const Mesh out = closeCracks(box, 1e-3, &rep);
  CHECK(rep.filledHoles == 1);
  CHECK(buildTopology(out).closedManifold());
  CHECK(signedVolume6(out) / 6 == doctest::Approx(1.0));  // oriented like its neighbours
  // a whole face gone (a loop of 40 edges) is a real opening
  Mesh open = weldIdenticalVertices(patchedBox(Vec3::Zero(), Vec3(1, 1, 1), n, 0.0, rng), nullptr);
  open.triangles.erase(open.triangles.begin(), open.triangles.begin() + 200);
  closeCracks(open, 1e-3, &rep);
  CHECK(rep.filledHoles == 0);
}
