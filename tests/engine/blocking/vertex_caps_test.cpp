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

}  // namespace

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
