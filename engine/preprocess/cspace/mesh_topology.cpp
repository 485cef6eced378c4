#include "engine/preprocess/cspace/mesh_topology.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <Eigen/Geometry>

#include "engine/geometry/predicates_impl.h"

namespace dismantle::cspace {

MeshTopology buildTopology(const Mesh& mesh) {
  MeshTopology t;
  const std::size_t nv = mesh.vertices.size();
  t.xyz.resize(3 * nv);
  for (std::size_t v = 0; v < nv; ++v)
    for (int c = 0; c < 3; ++c) t.xyz[3 * v + c] = mesh.vertices[v][c];
  t.triangles = mesh.triangles;

  // Directed half-edges (from, to, third vertex), sorted by undirected key.
  struct Half {
    std::uint32_t lo, hi, from, third;
  };
  std::vector<Half> halves;
  halves.reserve(3 * mesh.triangles.size());
  for (const Tri& f : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = f[k], b = f[(k + 1) % 3], c = f[(k + 2) % 3];
      halves.push_back({std::min(a, b), std::max(a, b), a, c});
    }
  }
  std::sort(halves.begin(), halves.end(), [](const Half& x, const Half& y) {
    return std::tie(x.lo, x.hi, x.from, x.third) < std::tie(y.lo, y.hi, y.from, y.third);
  });
  bool manifold = !mesh.triangles.empty();
  for (std::size_t i = 0; i < halves.size();) {
    std::size_t j = i;
    while (j < halves.size() && halves[j].lo == halves[i].lo && halves[j].hi == halves[i].hi) ++j;
    TopoEdge e;
    e.v0 = halves[i].lo;
    e.v1 = halves[i].hi;
    if (j - i == 2 && halves[i].from != halves[i + 1].from) {
      // Face 0 traverses v0 -> v1 (its third vertex w0); face 1 traverses v1 -> v0.
      const Half& h0 = halves[i].from == e.v0 ? halves[i] : halves[i + 1];
      const Half& h1 = halves[i].from == e.v0 ? halves[i + 1] : halves[i];
      e.w0 = h0.third;
      e.w1 = h1.third;
    } else {
      manifold = false;
      e.w0 = e.w1 = halves[i].third;
    }
    t.edges.push_back(e);
    i = j;
  }

  // Vertex neighbourhoods from the edges.
  std::vector<std::uint32_t> count(nv + 1, 0);
  for (const TopoEdge& e : t.edges) {
    ++count[e.v0];
    ++count[e.v1];
  }
  t.nbrStart.assign(nv + 1, 0);
  for (std::size_t v = 0; v < nv; ++v) t.nbrStart[v + 1] = t.nbrStart[v] + count[v];
  t.nbr.resize(t.nbrStart[nv]);
  std::vector<std::uint32_t> fill(t.nbrStart.begin(), t.nbrStart.end() - 1);
  for (const TopoEdge& e : t.edges) {
    t.nbr[fill[e.v0]++] = e.v1;
    t.nbr[fill[e.v1]++] = e.v0;
  }

  // Signed volume (rounded; only its clear sign is used).
  double vol = 0, scale = 0;
  for (const Tri& f : mesh.triangles) {
    const Vec3& a = mesh.vertices[f[0]];
    const Vec3& b = mesh.vertices[f[1]];
    const Vec3& c = mesh.vertices[f[2]];
    vol += a.dot(b.cross(c));
    scale += a.norm() * b.norm() * c.norm();
  }
  t.orientation = vol >= 0 ? 1 : -1;
  t.cullable = manifold && std::abs(vol) > 1e-9 * scale;

  // Edge convexity (rule 3): face 0 = (v0, v1, w0) has normal n0 = orientation·(v1−v0)×(w0−v0)
  // pointing out; the edge is reflex iff w1 lies strictly above that plane.
  if (manifold) {
    for (TopoEdge& e : t.edges) {
      const int s = pred::diffDet3Sign(t.vertex(e.v0), t.vertex(e.v1), t.vertex(e.v0), t.vertex(e.w0),
                                       t.vertex(e.v0), t.vertex(e.w1));
      e.reflex = s * t.orientation > 0;
    }
  }
  return t;
}

}  // namespace dismantle::cspace
