#include "engine/geometry/crack_repair.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>
#include <unordered_map>

#include "engine/geometry/bvh.h"
#include "engine/geometry/mesh_topology.h"

namespace dismantle {
namespace {

struct BoundaryEdge {
  std::uint32_t a, b;  // as its only triangle traverses it
  std::uint32_t tri;
};

std::vector<BoundaryEdge> boundaryEdges(const Mesh& m) {
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t>> e;  // lo, hi, from, tri
  e.reserve(3 * m.triangles.size());
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
      e.emplace_back(std::min(a, b), std::max(a, b), a, t);
    }
  std::sort(e.begin(), e.end());
  std::vector<BoundaryEdge> out;
  for (std::size_t i = 0; i < e.size();) {
    std::size_t j = i;
    while (j < e.size() && std::get<0>(e[j]) == std::get<0>(e[i]) && std::get<1>(e[j]) == std::get<1>(e[i])) ++j;
    if (j - i == 1) {
      const auto [lo, hi, from, tri] = e[i];
      out.push_back({from, from == lo ? hi : lo, tri});
    }
    i = j;
  }
  return out;
}

std::size_t edgeDefects(const Mesh& m) {
  const MeshTopology t = buildTopology(m);
  return t.boundaryEdges + t.nonManifoldEdges + t.misorientedEdges;
}

// Length of the shortest mesh edge at each vertex: a crack is narrow against its edges, while two
// vertices of one dense rim are at least an edge apart (welding those would collapse the rim).
std::vector<double> shortestEdge(const Mesh& m) {
  std::vector<double> s(m.vertices.size(), std::numeric_limits<double>::infinity());
  for (const Tri& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      const double len = (m.vertices[a] - m.vertices[b]).norm();
      s[a] = std::min(s[a], len);
      s[b] = std::min(s[b], len);
    }
  return s;
}

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

// Union of boundary vertices closer than tol and than half the shortest edge at either (cells of
// size tol, 27 neighbours); the smallest index of a set is its representative and keeps its
// position. Returns the number merged.
std::size_t weldBoundary(Mesh& m, double tol) {
  const std::vector<BoundaryEdge> be = boundaryEdges(m);
  std::vector<std::uint32_t> ids;
  for (const BoundaryEdge& e : be) ids.push_back(e.a), ids.push_back(e.b);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;  // every mesh edge, to never collapse one
  for (const Tri& t : m.triangles)
    for (int k = 0; k < 3; ++k) edges.emplace_back(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  auto adjacent = [&](std::uint32_t u, std::uint32_t v) {
    return std::binary_search(edges.begin(), edges.end(), std::make_pair(std::min(u, v), std::max(u, v)));
  };
  const std::vector<double> shortest = shortestEdge(m);
  // cell indices clamped so the conversion is defined for any tolerance and coordinate
  auto cellOf = [&](const Vec3& p, int c) {
    return static_cast<std::int64_t>(std::clamp(std::floor(p[c] / tol), -1e15, 1e15));
  };
  auto key = [](std::int64_t x, std::int64_t y, std::int64_t z) {  // unsigned: wraps, never overflows
    return static_cast<std::uint64_t>(x) * 73856093u ^ static_cast<std::uint64_t>(y) * 19349663u ^
           static_cast<std::uint64_t>(z) * 83492791u;
  };
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid;
  for (std::uint32_t v : ids) grid[key(cellOf(m.vertices[v], 0), cellOf(m.vertices[v], 1), cellOf(m.vertices[v], 2))].push_back(v);
  std::vector<std::uint32_t> parent(m.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (std::uint32_t v : ids) {
    const Vec3& p = m.vertices[v];
    const std::int64_t cx = cellOf(p, 0), cy = cellOf(p, 1), cz = cellOf(p, 2);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(key(cx + dx, cy + dy, cz + dz));
          if (it == grid.end()) continue;
          for (std::uint32_t u : it->second) {
            const double d = (m.vertices[u] - p).norm();
            if (u >= v || d > tol || !(d < 0.5 * std::min(shortest[u], shortest[v])) || adjacent(u, v)) continue;
            const std::uint32_t ru = findRoot(parent, u), rv = findRoot(parent, v);
            if (ru != rv) parent[std::max(ru, rv)] = std::min(ru, rv);
          }
        }
  }
  std::size_t merged = 0;
  for (std::uint32_t v : ids) merged += findRoot(parent, v) != v;
  std::vector<Tri> kept;
  for (Tri t : m.triangles) {
    for (auto& x : t) x = findRoot(parent, x);
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) kept.push_back(t);
  }
  m.triangles = std::move(kept);
  return merged;
}

// One pass of T-junction splits (at most one split edge per triangle per pass); returns the
// number of edges split.
std::size_t splitTJunctions(Mesh& m, double tol) {
  const std::vector<BoundaryEdge> be = boundaryEdges(m);
  if (be.empty()) return 0;
  std::vector<Aabb> boxes;
  for (const BoundaryEdge& e : be) {
    Aabb b;
    b.extend(m.vertices[e.a]);
    b.extend(m.vertices[e.b]);
    b.lo -= Vec3::Constant(tol);
    b.hi += Vec3::Constant(tol);
    boxes.push_back(b);
  }
  const Bvh bvh(boxes);
  const std::vector<double> shortest = shortestEdge(m);
  std::vector<std::uint32_t> ids;
  for (const BoundaryEdge& e : be) ids.push_back(e.a), ids.push_back(e.b);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<std::vector<std::pair<double, std::uint32_t>>> splits(be.size());
  for (std::uint32_t v : ids) {
    const Vec3& p = m.vertices[v];
    bvh.traverse([&](const Aabb& b) { return (p.array() >= b.lo.array()).all() && (p.array() <= b.hi.array()).all(); },
                 [&](std::uint32_t k) {
                   const BoundaryEdge& e = be[k];
                   const Tri& t = m.triangles[e.tri];
                   if (v == t[0] || v == t[1] || v == t[2]) return true;
                   const Vec3 &a = m.vertices[e.a], &b = m.vertices[e.b];
                   const Vec3 ab = b - a;
                   const double len2 = ab.squaredNorm();
                   if (!(len2 > 0)) return true;
                   const double s = (p - a).dot(ab) / len2;
                   if (!(s > 0 && s < 1)) return true;
                   // on the edge's interior, narrow against the edges at v and the distances to
                   // the ends (else it is a crack for welding, or a feature of its own)
                   const double d = (a + s * ab - p).norm();
                   if (d <= tol && d < 0.5 * shortest[v] && 2 * d < std::min((p - a).norm(), (p - b).norm()))
                     splits[k].emplace_back(s, v);
                   return true;
                 });
  }
  std::vector<bool> triTaken(m.triangles.size(), false);
  std::vector<Tri> added;
  std::size_t count = 0;
  for (std::size_t k = 0; k < be.size(); ++k) {
    if (splits[k].empty() || triTaken[be[k].tri]) continue;
    triTaken[be[k].tri] = true;
    ++count;
    auto& sp = splits[k];
    std::sort(sp.begin(), sp.end());
    sp.erase(std::unique(sp.begin(), sp.end(), [](auto& x, auto& y) { return x.second == y.second; }), sp.end());
    const Tri& t = m.triangles[be[k].tri];
    std::uint32_t c = 0;
    for (auto x : t)
      if (x != be[k].a && x != be[k].b) c = x;
    // a fan from the opposite corner keeps the triangle's orientation (a -> b as it traversed)
    std::uint32_t prev = be[k].a;
    for (const auto& [s, v] : sp) {
      added.push_back({prev, v, c});
      prev = v;
    }
    added.push_back({prev, be[k].b, c});
  }
  std::vector<Tri> out;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    if (!triTaken[t]) out.push_back(m.triangles[t]);
  out.insert(out.end(), added.begin(), added.end());
  m.triangles = std::move(out);
  return count;
}

// Holes of one missing triangle: a loop of three boundary edges (where two tessellations of
// different resolution leave a sliver between them) gets the triangle that reverses the loop's
// edges. Loops longer than `maxPerimeter` are left open (real openings). Returns the count.
std::size_t fillTriangleHoles(Mesh& m, double maxPerimeter) {
  const std::vector<BoundaryEdge> be = boundaryEdges(m);
  std::unordered_map<std::uint32_t, int> next;  // from-vertex -> boundary edge (-1: several)
  for (std::size_t k = 0; k < be.size(); ++k) {
    const auto [it, fresh] = next.emplace(be[k].a, static_cast<int>(k));
    if (!fresh) it->second = -1;
  }
  auto after = [&](std::uint32_t v) {
    const auto it = next.find(v);
    return it == next.end() ? -1 : it->second;
  };
  std::size_t filled = 0;
  for (const BoundaryEdge& e : be) {
    const int k1 = after(e.b);
    if (k1 < 0) continue;
    const std::uint32_t c = be[static_cast<std::size_t>(k1)].b;
    const int k2 = after(c);
    if (k2 < 0 || be[static_cast<std::size_t>(k2)].b != e.a || c == e.a) continue;
    if (!(e.a < e.b && e.a < c)) continue;  // each loop once, from its smallest vertex
    const double perimeter = (m.vertices[e.a] - m.vertices[e.b]).norm() + (m.vertices[e.b] - m.vertices[c]).norm() +
                             (m.vertices[c] - m.vertices[e.a]).norm();
    if (perimeter > maxPerimeter) continue;
    m.triangles.push_back({e.a, c, e.b});  // traverses a -> c -> b -> a: each edge reversed
    ++filled;
  }
  return filled;
}

void dropUnusedVertices(Mesh& m) {
  std::vector<std::uint32_t> index(m.vertices.size(), UINT32_MAX);
  std::vector<Vec3> used;
  for (Tri& t : m.triangles)
    for (auto& x : t) {
      if (index[x] == UINT32_MAX) index[x] = static_cast<std::uint32_t>(used.size()), used.push_back(m.vertices[x]);
      x = index[x];
    }
  m.vertices = std::move(used);
}

}  // namespace

Mesh closeCracks(const Mesh& input, double tolerance, CrackRepairReport* report) {
  CrackRepairReport rep;
  Mesh m = weldIdenticalVertices(input, nullptr);
  rep.boundaryEdgesBefore = rep.boundaryEdgesAfter = boundaryEdges(m).size();
  if (report) *report = rep;
  if (!(tolerance > 0) || rep.boundaryEdgesBefore == 0) return input;
  const std::size_t before = edgeDefects(m);
  const double diagonal = m.bbox().diagonal();
  rep.weldedVertices = weldBoundary(m, tolerance);
  for (int pass = 0; pass < 8; ++pass) {
    const std::size_t n = splitTJunctions(m, tolerance);
    rep.splitEdges += n;
    if (n == 0) break;
  }
  rep.filledHoles = fillTriangleHoles(m, 0.25 * diagonal);
  dropUnusedVertices(m);
  rep.boundaryEdgesAfter = boundaryEdges(m).size();
  rep.applied = edgeDefects(m) < before;
  if (!rep.applied) rep.boundaryEdgesAfter = rep.boundaryEdgesBefore;
  if (report) *report = rep;
  return rep.applied ? m : input;
}

}  // namespace dismantle
