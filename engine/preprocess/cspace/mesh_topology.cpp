#include "engine/preprocess/cspace/mesh_topology.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <tuple>

#include "engine/geometry/mesh_topology.h"
#include "engine/geometry/predicates_impl.h"
#include "engine/geometry/self_intersection.h"
#include "engine/preprocess/cspace/surface_gauss.h"

namespace dismantle::cspace {

namespace {

// Outward unit normal, or zero where unitCross cannot give one within the caps' margin.
void unitNormal(const MeshTopology& t, const Tri& f, double* n) {
  if (!unitCross(t.vertex(f[0]), t.vertex(f[1]), t.vertex(f[2]), n)) n[0] = n[1] = n[2] = 0;
  for (int k = 0; k < 3; ++k) n[k] *= t.orientation;
}

void buildGaussData(MeshTopology& t, const std::vector<std::vector<std::uint32_t>>& faces,
                    const std::vector<Cap>& surfaceCaps) {
  const std::size_t nv = t.vertexCount();
  std::vector<bool> reflexAt(nv, false);
  for (const TopoEdge& e : t.edges)
    if (e.reflex) reflexAt[e.v0] = reflexAt[e.v1] = true;
  t.convexVertex.assign(nv, false);
  std::vector<Cap> vcap(nv);
  for (std::uint32_t v = 0; v < nv; ++v) {
    bool convex = !reflexAt[v];
    // every incident face's plane must support the whole star (then the normal cone is the
    // conic hull of the incident face normals, enclosed by their cap)
    for (std::uint32_t f : faces[v]) {
      if (!convex) break;
      const Tri& tri = t.triangles[f];
      for (std::uint32_t k = t.nbrStart[v]; k < t.nbrStart[v + 1] && convex; ++k)
        convex = t.orientation * pred::diffDet3Sign(t.vertex(tri[0]), t.vertex(tri[1]), t.vertex(tri[0]),
                                                    t.vertex(tri[2]), t.vertex(v), t.vertex(t.nbr[k])) <=
                 0;
    }
    std::vector<const double*> pts;
    for (std::uint32_t f : faces[v]) pts.push_back(&t.faceNormal[3 * f]);
    vcap[v] = boundingCap(pts);
    // flat vertex: every neighbour exactly in the plane of the first incident face
    if (convex && !faces[v].empty()) {
      const Tri& tri = t.triangles[faces[v][0]];
      bool flat = true;
      for (std::uint32_t k = t.nbrStart[v]; k < t.nbrStart[v + 1] && flat; ++k)
        flat = pred::diffDet3Sign(t.vertex(tri[0]), t.vertex(tri[1]), t.vertex(tri[0]), t.vertex(tri[2]), t.vertex(v),
                                  t.vertex(t.nbr[k])) == 0;
      vcap[v].symmetric = flat;
    }
    t.convexVertex[v] = convex;
  }
  t.vertexBuckets.build(vcap, t.convexVertex, t.vertexBoxes());
  t.vertexReach.resize(nv);
  for (std::uint32_t v = 0; v < nv; ++v) t.vertexReach[v] = CapReach::of(t.convexVertex[v] ? vcap[v] : surfaceCaps[v]);
  // A non-convex vertex passes rule 1 only for orientation·n_f in its cone K (a concave vertex's
  // is bounded, a saddle's is not shown to be): its unoriented surface cap bounds that.
  std::vector<bool> nonConvex(nv);
  for (std::uint32_t v = 0; v < nv; ++v) nonConvex[v] = !t.convexVertex[v];
  t.nonConvexVertexBuckets.build(surfaceCaps, nonConvex, t.vertexBoxes());
  t.edgeCap.assign(t.edges.size(), Cap{});
  std::vector<bool> active(t.edges.size(), false);
  // face 0 of an edge is the triangle containing v0 -> v1 with third vertex w0; find both faces'
  // normals through the vertex star of v0
  for (std::size_t i = 0; i < t.edges.size(); ++i) {
    const TopoEdge& e = t.edges[i];
    if (e.reflex) continue;
    const double* n0 = nullptr;
    const double* n1 = nullptr;
    for (std::uint32_t f : faces[e.v0]) {
      const Tri& tri = t.triangles[f];
      bool hasV1 = false, hasW0 = false, hasW1 = false;
      for (auto x : tri) hasV1 |= x == e.v1, hasW0 |= x == e.w0, hasW1 |= x == e.w1;
      if (hasV1 && hasW0 && !n0)
        n0 = &t.faceNormal[3 * f];
      else if (hasV1 && hasW1)
        n1 = &t.faceNormal[3 * f];
    }
    if (!n0 || !n1) {
      t.edgeCap[i].radius = kWholeSphere;
    } else {
      t.edgeCap[i] = boundingCap({n0, n1});
      // flat edge: w1 exactly in the plane of face 0
      t.edgeCap[i].symmetric = pred::diffDet3Sign(t.vertex(e.v0), t.vertex(e.v1), t.vertex(e.v0), t.vertex(e.w0),
                                                  t.vertex(e.v0), t.vertex(e.w1)) == 0;
    }
    active[i] = true;
  }
  t.edgeBuckets.build(t.edgeCap, active, t.edgeBoxes());
  t.edgeReach.resize(t.edges.size());
  for (std::size_t i = 0; i < t.edges.size(); ++i) t.edgeReach[i] = CapReach::of(t.edgeCap[i]);
}

}  // namespace

void MeshTopology::bounds(double* lo, double* hi) const {
  for (int c = 0; c < 3; ++c) lo[c] = HUGE_VAL, hi[c] = -HUGE_VAL;
  for (std::size_t v = 0; v < vertexCount(); ++v)
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], xyz[3 * v + c]), hi[c] = std::max(hi[c], xyz[3 * v + c]);
}

std::vector<double> MeshTopology::vertexBoxes() const {
  std::vector<double> out(2 * xyz.size());
  for (std::size_t v = 0; v < vertexCount(); ++v)
    for (int c = 0; c < 3; ++c) out[6 * v + c] = out[6 * v + 3 + c] = xyz[3 * v + c];
  return out;
}

std::vector<double> MeshTopology::edgeBoxes() const {
  std::vector<double> out(6 * edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double a = vertex(edges[i].v0)[c], b = vertex(edges[i].v1)[c];
      out[6 * i + c] = std::min(a, b);
      out[6 * i + 3 + c] = std::max(a, b);
    }
  return out;
}

MeshTopology buildTopology(const Mesh& input) {
  // Loaders and CAD exports give each face patch its own copies of the shared vertices (glTF and
  // OBJ from STEP tessellators, Inventor per-face normals). Unwelded, such a solid has open
  // boundaries everywhere and culling would be switched off for it (100 % of the candidates kept:
  // as1-oc-214 needed 170M primitives). Bit-identical positions are the same point, so welding
  // them gives the same solid, the same primitive point sets (duplicates collapse) and hence the
  // same ray answers.
  const Mesh mesh = weldIdenticalVertices(input, nullptr);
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
  if (!manifold) {
    t.surfaceReason = "open or non-manifold";
  } else if (!t.cullable) {
    t.surfaceReason = "no clear volume";
  } else if (const SelfIntersection x = findSelfIntersection(mesh); x.found()) {
    // Shrinking a thin shell or closing cracks can leave it crossing itself: the solid rules
    // would then cull primitives that bound C (issue 18), so it is a surface.
    t.cullable = false;
    t.surfaceReason =
        "intersects itself (triangles " + std::to_string(x.first) + " and " + std::to_string(x.second) + ")";
  }

  // Edge convexity (rule 3): face 0 = (v0, v1, w0) has normal n0 = orientation·(v1−v0)×(w0−v0)
  // pointing out; the edge is reflex iff w1 lies strictly above that plane.
  if (manifold) {
    for (TopoEdge& e : t.edges) {
      const int s = pred::diffDet3Sign(t.vertex(e.v0), t.vertex(e.v1), t.vertex(e.v0), t.vertex(e.w0), t.vertex(e.v0),
                                       t.vertex(e.w1));
      e.reflex = s * t.orientation > 0;
    }
  }
  const std::size_t nf = t.triangles.size();
  t.faceNormal.assign(3 * nf, 0);
  for (std::size_t f = 0; f < nf; ++f) unitNormal(t, t.triangles[f], &t.faceNormal[3 * f]);
  std::vector<std::vector<std::uint32_t>> facesAt(nv);
  for (std::size_t f = 0; f < nf; ++f)
    for (auto v : t.triangles[f]) facesAt[v].push_back(static_cast<std::uint32_t>(f));
  const std::vector<Cap> surfaceCaps = surfaceVertexCaps(t, facesAt);
  if (t.cullable) buildGaussData(t, facesAt, surfaceCaps);
  buildSurfaceGaussData(t, surfaceCaps);
  return t;
}

}  // namespace dismantle::cspace
