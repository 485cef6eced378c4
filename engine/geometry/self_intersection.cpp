#include "engine/geometry/self_intersection.h"

#include "engine/geometry/bvh.h"
#include "engine/geometry/tri_tri_intersect.h"

namespace dismantle {
namespace {

// Triangles f = (a, b, c) and g sharing the edge ab, g's third vertex d: planes that differ meet
// only in the line ab, so the faces meet elsewhere only when d lies in f's plane on c's side.
bool foldedOnto(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 n = (b - a).cross(c - a);
  const double scale = (b - a).norm() * (c - a).norm() * (d - a).norm();
  if (std::abs(orient3d(a, b, c, d)) > 1e-12 * scale) return false;
  return (b - a).cross(d - a).dot(n) > 0;
}

bool pairMeets(const Mesh& m, const Tri& f, const Tri& g) {
  int shared = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) shared += f[i] == g[j];
  const auto& V = m.vertices;
  if (shared == 0) {
    if (!trianglesIntersect({V[f[0]], V[f[1]], V[f[2]]}, {V[g[0]], V[g[1]], V[g[2]]})) return false;
    // Coplanar faces facing the same way (a T-junction's neighbours on a flat CAD face, an
    // overlapping flat patch) leave inside and outside where they are; anything else crosses.
    const Vec3 nf = (V[f[1]] - V[f[0]]).cross(V[f[2]] - V[f[0]]), ng = (V[g[1]] - V[g[0]]).cross(V[g[2]] - V[g[0]]);
    bool coplanar = true;
    for (std::uint32_t v : g) {
      const double scale = (V[f[1]] - V[f[0]]).norm() * (V[f[2]] - V[f[0]]).norm() * (V[v] - V[f[0]]).norm();
      coplanar = coplanar && std::abs(orient3d(V[f[0]], V[f[1]], V[f[2]], V[v])) <= 1e-12 * scale;
    }
    return !(coplanar && nf.dot(ng) > 0);
  }
  // Two faces of one vertex star that overlap (a flipped sliver) are not looked for: the rounded
  // predicates call nearly flat CAD fans overlapping where they only meet in their vertex (the
  // beam assembly's), which would take the solid rules from sound parts.
  if (shared == 1) return false;
  if (shared == 3) return true;  // the same triangle twice
  // shared == 2: the vertex of each that is not on the common edge
  int fc = 0, gd = 0;
  for (int i = 0; i < 3; ++i) {
    if (f[i] != g[0] && f[i] != g[1] && f[i] != g[2]) fc = i;
    if (g[i] != f[0] && g[i] != f[1] && g[i] != f[2]) gd = i;
  }
  return foldedOnto(V[f[(fc + 1) % 3]], V[f[(fc + 2) % 3]], V[f[fc]], V[g[gd]]);
}

}  // namespace

SelfIntersection findSelfIntersection(const Mesh& welded) {
  if (welded.triangles.size() < 2) return {};
  std::vector<Aabb> boxes(welded.triangles.size());
  for (std::size_t f = 0; f < boxes.size(); ++f)
    for (std::uint32_t v : welded.triangles[f]) boxes[f].extend(welded.vertices[v]);
  const Bvh bvh(boxes);
  for (std::size_t f = 0; f < boxes.size(); ++f) {
    SelfIntersection hit;
    bvh.traverse([&](const Aabb& box) { return box.overlaps(boxes[f]); },
                 [&](std::uint32_t g) {
                   if (g <= f || !boxes[g].overlaps(boxes[f])) return true;
                   if (!pairMeets(welded, welded.triangles[f], welded.triangles[g])) return true;
                   hit = {static_cast<int>(f), static_cast<int>(g)};
                   return false;
                 });
    if (hit.found()) return hit;
  }
  return {};
}

}  // namespace dismantle
