#include "gpu/flat_bvh.h"

#include <algorithm>
#include <limits>

namespace dismantle::gpu {

FlatBvh buildFlatBvh(const std::vector<cspace::CPrim>& prims, const cspace::MeshTopology& A,
                     const cspace::MeshTopology& B) {
  FlatBvh out;
  const std::size_t n = prims.size();
  if (n == 0) return out;
  // Rounded primitive boxes and centres (b_i − a_i per coordinate, as the CPU reference rounds).
  std::vector<double> lo(3 * n), hi(3 * n), cen(3 * n);
  for (std::size_t k = 0; k < n; ++k)
    for (int c = 0; c < 3; ++c) {
      double l = std::numeric_limits<double>::infinity(), h = -l;
      for (int i = 0; i < 3; ++i) {
        const double q = B.vertex(prims[k].b[i])[c] - A.vertex(prims[k].a[i])[c];
        l = std::min(l, q);
        h = std::max(h, q);
      }
      lo[3 * k + c] = l;
      hi[3 * k + c] = h;
      cen[3 * k + c] = 0.5 * (l + h);
    }
  std::vector<std::uint32_t> idx(n);
  for (std::size_t k = 0; k < n; ++k) idx[k] = static_cast<std::uint32_t>(k);
  struct Job {
    int node, first, count;
  };
  out.nodes.reserve(n / 2 + 1);
  out.nodes.push_back({});
  std::vector<Job> stack{{0, 0, static_cast<int>(n)}};
  while (!stack.empty()) {
    const Job j = stack.back();
    stack.pop_back();
    FlatNode nd{};
    double clo[3], chi[3];
    for (int c = 0; c < 3; ++c) {
      nd.lo[c] = clo[c] = std::numeric_limits<double>::infinity();
      nd.hi[c] = chi[c] = -std::numeric_limits<double>::infinity();
    }
    for (int k = j.first; k < j.first + j.count; ++k)
      for (int c = 0; c < 3; ++c) {
        nd.lo[c] = std::min(nd.lo[c], lo[3 * idx[k] + c]);
        nd.hi[c] = std::max(nd.hi[c], hi[3 * idx[k] + c]);
        clo[c] = std::min(clo[c], cen[3 * idx[k] + c]);
        chi[c] = std::max(chi[c], cen[3 * idx[k] + c]);
      }
    if (j.count <= 4) {
      nd.left = -1;
      nd.first = j.first;
      nd.count = j.count;
      out.nodes[j.node] = nd;
      continue;
    }
    int axis = 0;
    for (int c = 1; c < 3; ++c)
      if (chi[c] - clo[c] > chi[axis] - clo[axis]) axis = c;
    const int mid = j.first + j.count / 2;
    std::nth_element(idx.begin() + j.first, idx.begin() + mid, idx.begin() + j.first + j.count,
                     [&](std::uint32_t x, std::uint32_t y) { return cen[3 * x + axis] < cen[3 * y + axis]; });
    nd.left = static_cast<int>(out.nodes.size());
    nd.count = 0;
    out.nodes.push_back({});
    out.nodes.push_back({});
    out.nodes[j.node] = nd;
    stack.push_back({nd.left, j.first, mid - j.first});
    stack.push_back({nd.left + 1, mid, j.first + j.count - mid});
  }
  out.prims.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const cspace::CPrim& p = prims[idx[k]];
    FlatPrim& f = out.prims[k];
    for (int i = 0; i < 3; ++i) f.b[i] = p.b[i], f.a[i] = p.a[i];
    f.dropAxis = p.dropAxis;
    f.pad_ = 0;
  }
  return out;
}

}  // namespace dismantle::gpu
