#include "engine/geometry/mesh_topology.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>
#include <tuple>

namespace dismantle {

MeshTopology buildTopology(const Mesh& mesh) {
  MeshTopology topo;
  const std::size_t nv = mesh.vertices.size(), nt = mesh.triangles.size();
  topo.irregular.assign(nv, 0);
  topo.starBegin.assign(nv + 1, 0);
  for (const Tri& t : mesh.triangles)
    for (std::uint32_t k : t) ++topo.starBegin[k + 1];
  std::partial_sum(topo.starBegin.begin(), topo.starBegin.end(), topo.starBegin.begin());
  topo.starList.resize(topo.starBegin[nv]);
  std::vector<std::uint32_t> fill(topo.starBegin.begin(), topo.starBegin.end() - 1);
  for (std::uint32_t f = 0; f < nt; ++f)
    for (std::uint32_t k : mesh.triangles[f]) topo.starList[fill[k]++] = f;  // ascending f

  // Edges as (lo, hi, forward?) records, sorted so equal edges are adjacent.
  struct E {
    std::uint32_t lo, hi;
    bool forward;
  };
  std::vector<E> edges;
  edges.reserve(3 * nt);
  for (const Tri& t : mesh.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ++topo.degenerateTriangles;
      for (std::uint32_t k : t) topo.irregular[k] = 1;
      continue;
    }
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = t[i], b = t[(i + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), a < b});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const E& x, const E& y) {
    return std::tie(x.lo, x.hi, x.forward) < std::tie(y.lo, y.hi, y.forward);
  });
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    const std::size_t n = j - i;
    bool bad = false;
    if (n == 1) {
      ++topo.boundaryEdges;
      bad = true;
    } else if (n > 2) {
      ++topo.nonManifoldEdges;
      bad = true;
    } else if (edges[i].forward == edges[i + 1].forward) {
      ++topo.misorientedEdges;
      bad = true;
    }
    if (bad) topo.irregular[edges[i].lo] = topo.irregular[edges[i].hi] = 1;
    i = j;
  }

  // Bow-tie vertices: the faces around v must form one fan (connected through edges at v).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> spokes;  // (other vertex, local face)
  std::vector<std::uint32_t> parent;
  for (std::uint32_t v = 0; v < nv; ++v) {
    const auto st = topo.star(v);
    if (st.size() < 2 || topo.irregular[v]) continue;
    spokes.clear();
    parent.resize(st.size());
    std::iota(parent.begin(), parent.end(), 0u);
    for (std::uint32_t i = 0; i < st.size(); ++i)
      for (std::uint32_t k : mesh.triangles[st[i]])
        if (k != v) spokes.push_back({k, i});
    std::sort(spokes.begin(), spokes.end());
    const auto find = [&](std::uint32_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (std::size_t i = 1; i < spokes.size(); ++i)
      if (spokes[i].first == spokes[i - 1].first) parent[find(spokes[i].second)] = find(spokes[i - 1].second);
    std::uint32_t roots = 0;
    for (std::uint32_t i = 0; i < st.size(); ++i) roots += find(i) == i;
    if (roots > 1) {
      ++topo.bowtieVertices;
      topo.irregular[v] = 1;
    }
  }
  return topo;
}

Mesh weldIdenticalVertices(const Mesh& mesh, std::vector<std::uint32_t>* map) {
  const std::size_t n = mesh.vertices.size();
  std::vector<std::uint32_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0u);
  const auto key = [&](std::uint32_t i) {
    const Vec3& v = mesh.vertices[i];
    return std::make_tuple(v.x(), v.y(), v.z(), i);
  };
  std::sort(idx.begin(), idx.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  std::vector<std::uint32_t> first(n);  // representative (smallest input index) of each vertex
  for (std::size_t k = 0; k < n;) {
    std::size_t j = k;
    while (j < n && mesh.vertices[idx[j]] == mesh.vertices[idx[k]]) ++j;
    for (std::size_t m = k; m < j; ++m) first[idx[m]] = idx[k];
    k = j;
  }
  Mesh out;
  std::vector<std::uint32_t> welded(n, 0);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (first[i] == i) {
      welded[i] = static_cast<std::uint32_t>(out.vertices.size());
      out.vertices.push_back(mesh.vertices[i]);
    } else {
      welded[i] = welded[first[i]];
    }
  }
  out.triangles.reserve(mesh.triangles.size());
  for (const Tri& t : mesh.triangles) out.triangles.push_back({welded[t[0]], welded[t[1]], welded[t[2]]});
  if (map) *map = std::move(welded);
  return out;
}

double signedVolume6(const Mesh& mesh) {
  double s = 0;
  for (const Tri& t : mesh.triangles)
    s += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return s;
}

}  // namespace dismantle
