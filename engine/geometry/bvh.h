#pragma once
// A bounding-volume hierarchy over primitive boxes, for proximity queries (safety radii in mesh
// shrinking §4.1.3.2, contacts §4.1.4, point-in-solid rays). The thesis used a 4×4×4 cell grid;
// a BVH needs no threshold distance and adapts to meshes with very different triangle sizes.
// Built by median splits with index tie-breaks, so the tree depends only on the input boxes.
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/geometry/bvh_walk_impl.h"
#include "engine/geometry/mesh.h"
#include "engine/geometry/types.h"

namespace dismantle {

class Bvh {
 public:
  struct Node {
    Aabb box;
    std::uint32_t first = 0;  // leaf: first index into order(); inner: index of the left child
    std::uint32_t count = 0;  // leaf: number of primitives; inner: 0 (right child = left + 1)
  };

  Bvh() = default;
  explicit Bvh(const std::vector<Aabb>& boxes, int leafSize = 4);
  // Over the triangles of a mesh.
  static Bvh ofTriangles(const Mesh& mesh);

  bool empty() const { return nodes_.empty(); }
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<std::uint32_t>& order() const { return order_; }
  const Aabb& bounds() const { return nodes_.front().box; }

  // Depth-first traversal: descends into a node when enter(node.box) is true and calls
  // visit(primitive) for each primitive of an entered leaf; visit returning false stops.
  template <class Enter, class Visit>
  void traverse(Enter&& enter, Visit&& visit) const {
    if (nodes_.empty()) return;
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (!enter(n.box)) continue;
      if (n.count > 0) {
        for (std::uint32_t k = n.first; k < n.first + n.count; ++k)
          if (!visit(order_[k])) return;
      } else {
        stack[top++] = n.first + 1;
        stack[top++] = n.first;
      }
    }
  }

  // Branch and bound for minimum queries: visits leaves nearest box first and skips every node
  // with boxDistSq(node.box) >= boundSq; visit(primitive) may lower boundSq (it is re-read after
  // each call). Returns early when boundSq reaches 0. The walk is geom::nearestFirstWalk, shared
  // with the CUDA backend.
  template <class BoxDistSq, class Visit>
  void nearestFirst(BoxDistSq&& boxDistSq, Visit&& visit, double& boundSq) const {
    if (nodes_.empty()) return;
    geom::nearestFirstWalk([&](std::uint32_t i) { return boxDistSq(nodes_[i].box); },
                           [&](std::uint32_t i) { return nodes_[i].first; }, [&](std::uint32_t i) { return nodes_[i].count; },
                           order_.data(), visit, boundSq);
  }

 private:
  void build(const std::vector<Aabb>& boxes, std::uint32_t node, std::uint32_t begin, std::uint32_t end,
             int leafSize, int depth);

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;
};

// Box of one triangle of a mesh.
Aabb triangleBox(const Mesh& mesh, std::size_t tri);

// Simultaneous traversal of two trees: for every pair of leaves whose boxes pass
// enter(boxA, boxB), visit(primA, primB) is called; visit returning false stops everything.
// Returns false when stopped early.
template <class Enter, class Visit>
bool traversePairs(const Bvh& a, const Bvh& b, Enter&& enter, Visit&& visit) {
  if (a.empty() || b.empty()) return true;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{0u, 0u}};
  const auto& na = a.nodes();
  const auto& nb = b.nodes();
  while (!stack.empty()) {
    const auto [ia, ib] = stack.back();
    stack.pop_back();
    const Bvh::Node& x = na[ia];
    const Bvh::Node& y = nb[ib];
    if (!enter(x.box, y.box)) continue;
    const bool leafX = x.count > 0, leafY = y.count > 0;
    if (leafX && leafY) {
      for (std::uint32_t i = x.first; i < x.first + x.count; ++i)
        for (std::uint32_t j = y.first; j < y.first + y.count; ++j)
          if (!visit(a.order()[i], b.order()[j])) return false;
    } else if (!leafX && (leafY || (x.box.hi - x.box.lo).squaredNorm() >= (y.box.hi - y.box.lo).squaredNorm())) {
      stack.push_back({x.first + 1, ib});
      stack.push_back({x.first, ib});
    } else {
      stack.push_back({ia, y.first + 1});
      stack.push_back({ia, y.first});
    }
  }
  return true;
}

}  // namespace dismantle
