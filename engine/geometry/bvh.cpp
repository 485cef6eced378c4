#include "engine/geometry/bvh.h"

#include <algorithm>
#include <numeric>

namespace dismantle {

Aabb triangleBox(const Mesh& mesh, std::size_t tri) {
  Aabb b;
  for (std::uint32_t k : mesh.triangles[tri]) b.extend(mesh.vertices[k]);
  return b;
}

Bvh::Bvh(const std::vector<Aabb>& boxes, int leafSize) {
  if (boxes.empty()) return;
  order_.resize(boxes.size());
  std::iota(order_.begin(), order_.end(), 0u);
  nodes_.reserve(2 * boxes.size() / std::max(1, leafSize) + 2);
  nodes_.emplace_back();
  build(boxes, 0, 0, static_cast<std::uint32_t>(boxes.size()), std::max(1, leafSize), 0);
}

Bvh Bvh::ofTriangles(const Mesh& mesh) {
  std::vector<Aabb> boxes(mesh.triangles.size());
  for (std::size_t t = 0; t < boxes.size(); ++t) boxes[t] = triangleBox(mesh, t);
  return Bvh(boxes);
}

void Bvh::build(const std::vector<Aabb>& boxes, std::uint32_t node, std::uint32_t begin, std::uint32_t end,
                int leafSize, int depth) {
  Aabb box, centres;
  for (std::uint32_t k = begin; k < end; ++k) {
    box.extend(boxes[order_[k]]);
    centres.extend(boxes[order_[k]].center());
  }
  nodes_[node].box = box;
  const Vec3 ext = centres.hi - centres.lo;
  // Depth limit keeps the traversal stack (128) safe; median splits give depth ~log2(n) anyway.
  if (end - begin <= static_cast<std::uint32_t>(leafSize) || depth >= 60 || ext.maxCoeff() <= 0) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
    return;
  }
  int axis = 0;
  ext.maxCoeff(&axis);
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](std::uint32_t p, std::uint32_t q) {
                     const double cp = boxes[p].lo[axis] + boxes[p].hi[axis];
                     const double cq = boxes[q].lo[axis] + boxes[q].hi[axis];
                     return cp < cq || (cp == cq && p < q);
                   });
  const auto left = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[node].first = left;
  nodes_[node].count = 0;
  build(boxes, left, begin, mid, leafSize, depth + 1);
  build(boxes, left + 1, mid, end, leafSize, depth + 1);
}

}  // namespace dismantle
