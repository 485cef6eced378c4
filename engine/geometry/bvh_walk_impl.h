#pragma once
// The nearest-first branch and bound of Bvh::nearestFirst (bvh.h), written once and DISMANTLE_HD:
// the CPU and the CUDA backend's safety radii (gpu/cuda_safety_radius.cu) walk a tree in the same
// order, so every bound, every pruned node and every answer is the same on both.
#include <cstdint>

#include "engine/core/hd.h"

namespace dismantle::geom {

// Visits leaves nearest box first and skips every node whose box distance (nodeDistSq(i)) is not
// below boundSq; visit(primitive) may lower boundSq (re-read after each call). Returns early when
// boundSq reaches 0. Nodes are Bvh's: node i is a leaf when count(i) > 0 (primitives
// order[first(i) .. first(i) + count(i))), else its children are first(i) and first(i) + 1.
template <class NodeDistSq, class First, class Count, class Visit>
DISMANTLE_HD void nearestFirstWalk(NodeDistSq&& nodeDistSq, First&& first, Count&& count, const std::uint32_t* order,
                                   Visit&& visit, double& boundSq) {
  struct Entry {
    std::uint32_t index;
    double d;
  };
  Entry stack[128];  // Bvh's depth is at most 60, and each level leaves at most one entry behind
  int top = 0;
  stack[top++] = {0u, nodeDistSq(0u)};
  while (top > 0) {
    const Entry e = stack[--top];
    if (!(e.d < boundSq)) continue;
    const std::uint32_t n = count(e.index);
    const std::uint32_t f = first(e.index);
    if (n > 0) {
      for (std::uint32_t k = f; k < f + n; ++k) {
        visit(order[k]);
        if (boundSq <= 0) return;
      }
      continue;
    }
    const double dl = nodeDistSq(f), dr = nodeDistSq(f + 1);
    const bool leftFirst = dl <= dr;
    const Entry nearer{leftFirst ? f : f + 1, leftFirst ? dl : dr};
    const Entry farther{leftFirst ? f + 1 : f, leftFirst ? dr : dl};
    if (farther.d < boundSq) stack[top++] = farther;
    if (nearer.d < boundSq) stack[top++] = nearer;
  }
}

}  // namespace dismantle::geom
