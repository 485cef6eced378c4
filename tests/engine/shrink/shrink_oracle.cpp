#include "shrink_oracle.h"

#include <algorithm>

#include "engine/geometry/point_in_solid.h"
#include "engine/geometry/tri_tri_intersect.h"

namespace dismantle::test {
namespace {

int sharedVertices(const Tri& a, const Tri& b) {
  int n = 0;
  for (auto x : a)
    for (auto y : b) n += x == y;
  return n;
}

TriangleVerts verts(const Mesh& m, const Tri& t) { return {m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]}; }

}  // namespace

std::size_t selfIntersections(const Mesh& m) {
  std::size_t n = 0;
  std::vector<Aabb> boxes;
  for (const Tri& t : m.triangles) {
    Aabb b;
    for (auto k : t) b.extend(m.vertices[k]);
    boxes.push_back(b);
  }
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    for (std::size_t j = i + 1; j < m.triangles.size(); ++j)
      if (boxes[i].overlaps(boxes[j]) && sharedVertices(m.triangles[i], m.triangles[j]) == 0 &&
          trianglesIntersect(verts(m, m.triangles[i]), verts(m, m.triangles[j])))
        ++n;
  return n;
}

ShrinkCheck checkShrunk(const Mesh& original, const Mesh& shrunk) {
  ShrinkCheck c;
  for (std::size_t v = 0; v < original.vertices.size(); ++v) {
    const double d = (shrunk.vertices[v] - original.vertices[v]).norm();
    c.maxDisplacement = std::max(c.maxDisplacement, d);
    if (d == 0) continue;
    ++c.movedVertices;
    if (!(std::abs(windingNumber(original, shrunk.vertices[v])) > 0.5)) ++c.outsideVertices;
  }
  c.intersectingPairs = selfIntersections(shrunk);
  const Mesh& m = shrunk;
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    for (std::size_t j = i + 1; j < m.triangles.size(); ++j) {
      const Tri& a = m.triangles[i];
      const Tri& b = m.triangles[j];
      if (sharedVertices(a, b) != 1) continue;
      std::uint32_t s = 0;
      for (auto x : a)
        for (auto y : b)
          if (x == y) s = x;
      const auto others = [&](const Tri& t) {
        const int k = t[0] == s ? 0 : (t[1] == s ? 1 : 2);
        return std::pair{m.vertices[t[(k + 1) % 3]], m.vertices[t[(k + 2) % 3]]};
      };
      const auto [a1, a2] = others(a);
      const auto [b1, b2] = others(b);
      if (starPairIntersects(m.vertices[s], a1, a2, b1, b2)) ++c.foldedStarPairs;
    }
  }
  return c;
}

}  // namespace dismantle::test
