#include "engine/preprocess/cspace/start_overlap.h"

#include "engine/geometry/tri_tri_intersect.h"
#include "engine/geometry/triangle_distance.h"

namespace dismantle::cspace {
namespace {

TriangleVerts corners(const Mesh& m, const Tri& t, const Vec3& shift) {
  return {m.vertices[t[0]] + shift, m.vertices[t[1]] + shift, m.vertices[t[2]] + shift};
}

Aabb boxOf(const TriangleVerts& v) {
  Aabb b;
  for (const Vec3& p : v) b.extend(p);
  return b;
}

}  // namespace

OverlapShapes::OverlapShapes(const std::vector<MeshTopology>& topology) {
  groups_.reserve(topology.size());
  for (const MeshTopology& t : topology) {
    auto g = std::make_unique<Group>();
    for (std::size_t v = 0; v < t.vertexCount(); ++v)
      g->mesh.vertices.emplace_back(t.vertex(v)[0], t.vertex(v)[1], t.vertex(v)[2]);
    g->mesh.triangles = t.triangles;
    g->bvh = Bvh::ofTriangles(g->mesh);
    g->box = g->mesh.bbox();
    if (t.cullable) g->inside = std::make_unique<SolidInsideTest>(g->mesh);
    groups_.push_back(std::move(g));
  }
}

bool OverlapShapes::surfacesWithin(const Group& a, const Group& b, const Vec3& x, double r) const {
  if (a.bvh.empty() || b.bvh.empty()) return false;
  const double r2 = r * r;
  const Aabb bBox = b.box;
  bool found = false;
  a.bvh.traverse([&](const Aabb& box) { return boxDistanceSq(box.translated(x), bBox) <= r2; },
                 [&](std::uint32_t i) {
                   const TriangleVerts ta = corners(a.mesh, a.mesh.triangles[i], x);
                   const Aabb taBox = boxOf(ta);
                   b.bvh.traverse([&](const Aabb& box) { return boxDistanceSq(box, taBox) <= r2; },
                                  [&](std::uint32_t j) {
                                    const TriangleVerts tb = corners(b.mesh, b.mesh.triangles[j], Vec3::Zero());
                                    found = r > 0 ? triangleTriangleDistanceSqBelow(ta, tb, r2) <= r2
                                                  : trianglesIntersect(ta, tb);
                                    return !found;
                                  });
                   return !found;
                 });
  return found;
}

bool OverlapShapes::containsEither(const Group& a, const Group& b, const Vec3& x) const {
  // Only called once the surfaces are known apart: then one vertex decides containment.
  if (!a.inside || !b.inside || a.mesh.vertices.empty() || b.mesh.vertices.empty()) return false;
  return b.inside->inside(a.mesh.vertices.front() + x) || a.inside->inside(b.mesh.vertices.front() - x);
}

bool OverlapShapes::overlapsAt(int ga, int gb, const Vec3& x) const {
  const Group& a = *groups_[static_cast<std::size_t>(ga)];
  const Group& b = *groups_[static_cast<std::size_t>(gb)];
  if (a.mesh.vertices.empty() || b.mesh.vertices.empty()) return false;
  if (boxDistanceSq(a.box.translated(x), b.box) > 0) return false;
  return surfacesWithin(a, b, x, 0) || containsEither(a, b, x);
}

bool OverlapShapes::mayOverlapNear(int ga, int gb, const Vec3& x, double r) const {
  const Group& a = *groups_[static_cast<std::size_t>(ga)];
  const Group& b = *groups_[static_cast<std::size_t>(gb)];
  if (a.mesh.vertices.empty() || b.mesh.vertices.empty()) return false;
  if (boxDistanceSq(a.box.translated(x), b.box) > r * r) return false;
  return surfacesWithin(a, b, x, r) || containsEither(a, b, x);
}

PrimaryStartCheck::PrimaryStartCheck(const OverlapShapes& shapes, int groupA, int groupB, const double* o, double delta)
    : shapes_(shapes), ga_(groupA), gb_(groupB), o_(o[0], o[1], o[2]), delta_(delta) {}

int PrimaryStartCheck::firstBlockedStop(int walked, const double* p) {
  if (walked == 1) return 1;  // the segment (0, Δ] already meets C: stop 1 either way
  // Far from B at o (more than Δ), no point within Δ/2 of o is in C: the walk is right.
  if (near_ < 0) near_ = shapes_.mayOverlapNear(ga_, gb_, o_, delta_) ? 1 : 0;
  if (!near_) return walked;
  const Vec3 pv(p[0], p[1], p[2]);
  for (const Known& k : known_)
    if (k.p == pv) return k.overlap ? 1 : walked;
  const bool overlap = shapes_.overlapsAt(ga_, gb_, o_ + (0.5 * delta_) * pv);
  known_.push_back({pv, overlap});
  return overlap ? 1 : walked;
}

}  // namespace dismantle::cspace
