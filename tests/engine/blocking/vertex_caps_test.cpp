// The per-vertex caps that prefilter rule 1 (CapReach, surface_gauss.cpp's dualCone, the "none"
// caps) never turn away a direction the exact rule keeps. Directions are tried where rule 1 is
// decided: on and near the extreme rays ±(e_i × e_j) of every vertex's cone, the incident face
// normals, and at random. Each is made a face (0, u, w) whose exact normal is the direction,
// rounded; the rule is evaluated with the exact sign of that normal against each neighbour edge.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <random>
#include <string>

#include "engine/geometry/predicates_impl.h"
#include "engine/io/load.h"
#include "engine/preprocess/cspace/mesh_topology.h"
#include "samples/builders/samples.h"
#include "test_effort.h"

using namespace dismantle;
using namespace dismantle::cspace;

namespace {

struct Face {
  double p[3][3];
  double unit[3];  // its unit normal, as the C-space build computes it (unitCross)
};

// A face at the origin whose normal is d (rounded): (0, u, w) with u ⊥ d, w = d × u.
bool faceWithNormal(const Eigen::Vector3d& d, Face& f) {
  const Eigen::Vector3d n = d.normalized();
  const Eigen::Vector3d u = n.unitOrthogonal(), w = n.cross(u);
  for (int c = 0; c < 3; ++c) f.p[0][c] = 0, f.p[1][c] = u[c], f.p[2][c] = w[c];
  return unitCross(f.p[0], f.p[1], f.p[2], f.unit);
}

struct Counts {
  long solidKept = 0, surfaceKept = 0, tried = 0, noneVertices = 0;
};

// Rule 1 for face f against vertex v of t, with exact signs: solid form (every neighbour on the
// normal's closed side), surface form (not neighbours strictly on both sides).
void checkVertex(const MeshTopology& t, std::uint32_t v, const Face& f, Counts& n) {
  bool above = false, below = false;
  for (std::uint32_t k = t.nbrStart[v]; k < t.nbrStart[v + 1]; ++k) {
    const int s = pred::diffDet3Sign(f.p[0], f.p[1], f.p[0], f.p[2], t.vertex(v), t.vertex(t.nbr[k]));
    above = above || s > 0;
    below = below || s < 0;
  }
  ++n.tried;
  const double neg[3] = {-f.unit[0], -f.unit[1], -f.unit[2]};
  if (!(above && below)) {
    ++n.surfaceKept;
    REQUIRE_MESSAGE(t.surfaceVertexReach[v].mayHold(f.unit), "vertex ", v);
  }
  if (t.cullable && !below) {  // orientation +1 for the made face: its normal is outward
    ++n.solidKept;
    REQUIRE_MESSAGE(t.vertexReach[v].mayHold(neg), "vertex ", v);
  }
}

void checkMesh(const Mesh& mesh, std::mt19937_64& rng, Counts& n, int randomPerVertex) {
  const MeshTopology t = buildTopology(mesh);
  std::normal_distribution<double> N(0, 1);
  for (std::uint32_t v = 0; v < t.vertexCount(); ++v) {
    if (t.surfaceVertexReach[v].minDot > 2) ++n.noneVertices;
    const Eigen::Map<const Eigen::Vector3d> y(t.vertex(v));
    std::vector<Eigen::Vector3d> dirs;
    for (std::uint32_t i = t.nbrStart[v]; i < t.nbrStart[v + 1]; ++i)
      for (std::uint32_t j = i + 1; j < t.nbrStart[v + 1]; ++j) {
        const Eigen::Vector3d ei = Eigen::Map<const Eigen::Vector3d>(t.vertex(t.nbr[i])) - y;
        const Eigen::Vector3d ej = Eigen::Map<const Eigen::Vector3d>(t.vertex(t.nbr[j])) - y;
        const Eigen::Vector3d c = ei.cross(ej);
        if (c.norm() > 0) dirs.push_back(c), dirs.push_back(-c);
      }
    for (std::size_t f = 0; f < t.triangles.size() && dirs.size() < 400; ++f)
      for (auto x : t.triangles[f])
        if (x == v) {
          const Eigen::Vector3d fn(&t.faceNormal[3 * f]);
          if (fn.norm() > 0) dirs.push_back(fn), dirs.push_back(-fn);
        }
    const std::size_t exact = dirs.size();
    for (std::size_t k = 0; k < exact; ++k)  // near each: 1e-12 .. 1e-2 rad off
      for (const double scale : {1e-12, 1e-9, 1e-6, 1e-4, 1e-2})
        dirs.push_back(dirs[k].normalized() + scale * Eigen::Vector3d(N(rng), N(rng), N(rng)));
    for (int k = 0; k < randomPerVertex; ++k) dirs.push_back(Eigen::Vector3d(N(rng), N(rng), N(rng)));
    for (const Eigen::Vector3d& d : dirs) {
      Face f;
      if (d.norm() > 0 && faceWithNormal(d, f)) checkVertex(t, v, f, n);
    }
  }
}

// A bumpy star: a vertex with 3..12 neighbours on a ring, random heights (saddles, rims, cones,
// nearly flat fans), closed by a far apex so the mesh is a solid.
Mesh randomStar(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(-1, 1);
  std::uniform_int_distribution<int> deg(3, 12);
  const int k = deg(rng);
  const double bump = std::pow(10.0, -6 * (U(rng) + 1) / 2);  // 1e-6 .. 1 (near-flat to steep)
  Mesh m;
  m.vertices.push_back(Vec3(0, 0, 0));
  for (int i = 0; i < k; ++i) {
    const double a = 2 * 3.14159265358979 * (i + 0.3 * U(rng)) / k;
    m.vertices.push_back(Vec3(std::cos(a), std::sin(a), bump * U(rng)));
  }
  m.vertices.push_back(Vec3(0, 0, -3));
  const auto apex = static_cast<std::uint32_t>(k + 1);
  for (int i = 0; i < k; ++i) {
    const auto a = static_cast<std::uint32_t>(1 + i), b = static_cast<std::uint32_t>(1 + (i + 1) % k);
    m.triangles.push_back({0, a, b});
    m.triangles.push_back({apex, b, a});
  }
  return m;
}

// A needle-shaped pit: a hexagonal prism (x from −10 to 1000, radius 1) with a conical hole from
// its front face down to a point at the origin, 1000 deep and 1e-4 across. From the pit's bottom
// (a non-convex vertex) every neighbour lies within 1e-7 rad of +x, so dualCone keeps one of those
// directions (the others are near-parallel), K is a half-space and no pair is left to form extreme
// rays: the whole sphere, never "no direction" (a vertex the buckets would hand no face at all).
Mesh needlePit() {
  Mesh m;
  auto ring = [&](double x, double r) {
    for (int i = 0; i < 6; ++i) {
      const double a = 2 * 3.14159265358979 * i / 6;
      m.vertices.push_back(Vec3(x, r * std::cos(a), r * std::sin(a)));
    }
  };
  m.vertices.push_back(Vec3(0, 0, 0));  // 0: the pit's bottom
  ring(1000, 5e-4);                     // 1..6: the pit's rim
  ring(1000, 1);                        // 7..12: the front face's outer edge
  ring(-10, 1);                         // 13..18: the back face's edge
  m.vertices.push_back(Vec3(-10, 0, 0));  // 19
  for (std::uint32_t i = 0; i < 6; ++i) {
    const std::uint32_t j = (i + 1) % 6;
    const std::uint32_t r0 = 1 + i, r1 = 1 + j, o0 = 7 + i, o1 = 7 + j, k0 = 13 + i, k1 = 13 + j;
    m.triangles.push_back({0, r0, r1});  // the pit's wall, facing its axis
    m.triangles.push_back({r0, o0, o1});  // the front annulus
    m.triangles.push_back({r0, o1, r1});
    m.triangles.push_back({o0, k0, k1});  // the side
    m.triangles.push_back({o0, k1, o1});
    m.triangles.push_back({19, k1, k0});  // the back
  }
  return m;
}

}  // namespace

TEST_CASE("a vertex whose neighbours all lie along one direction keeps every direction rule 1 keeps") {
  std::mt19937_64 rng(7);
  Counts n;
  const Mesh m = needlePit();
  const MeshTopology t = buildTopology(m);
  // The surface caps are dualCone's for every vertex of every mesh (the solid ones reuse them for
  // non-convex vertices, when the mesh is cullable: this sliver-walled one is not, tri_tri's
  // rounded test calls its pit wall and the front face crossing).
  checkMesh(m, rng, n, 200);
  CHECK(n.surfaceKept > 100);
  CHECK(t.surfaceVertexReach[0].anywhere());
}

TEST_CASE("vertex caps hold every direction rule 1 keeps, solid and surface form") {
  std::mt19937_64 rng(20261221);
  Counts n;
  for (int s = 0; s < dismantle::test::effort(300, 60); ++s) checkMesh(randomStar(rng), rng, n, 20);
  const std::string data = std::string(DISMANTLE_SOURCE_DIR) + "/tests/data/";
  for (const char* m : {"iv_vise/vise.iv", "step_as1-oc-214/derived/as1-oc-214.glb"}) {
    const Assembly as = loadAssembly(data + m);
    for (const PartGroup& g : as.groups) checkMesh(g.shape, rng, n, 2);
  }
  MESSAGE("directions tried ", n.tried, ", kept by the surface rule ", n.surfaceKept, ", by the solid rule ",
          n.solidKept, "; vertices whose cone is {0}: ", n.noneVertices);
  CHECK(n.solidKept > 1000);  // the boundary cases were reached
  CHECK(n.noneVertices > 0);
}
