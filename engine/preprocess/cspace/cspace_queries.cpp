// The sample rays of a singular action (§4.1.5.2) in one BVH traversal instead of one per ray:
// they share their origin and lie within α of each other, so they mostly visit the same nodes.
// Every answer is still the exact primitive test; the boxes only decide what needs testing.
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/preprocess/cspace/cspace_object.h"

namespace dismantle::cspace {
std::uint64_t CSpaceObject::sampleHits(const double* o, const double* dirs, std::uint64_t want) const {
  if (nodes_.empty() || !want) return 0;
  RayOrigin r;
  for (int c = 0; c < 3; ++c) r.o[c] = o[c], r.p[c] = 0;
  r.T = 0;
  const double pad = queryPad(scale_, r);
  const double inf = std::numeric_limits<double>::infinity();
  std::uint64_t open = want, result = 0;
  struct Item {
    int node;
    std::uint64_t rays;
  };
  Item stack[128];
  int sp = 0;
  stack[sp++] = {0, want};
  while (sp > 0 && open) {
    const Item it = stack[--sp];
    const BvhNode& nd = nodes_[it.node];
    std::uint64_t rays = 0;
    for (std::uint64_t m = it.rays & open; m; m &= m - 1) {
      const int j = __builtin_ctzll(m);
      double tEnter;
      if (rayEntersNode(nd, o, dirs + 3 * j, inf, pad, tEnter)) rays |= std::uint64_t{1} << j;
    }
    if (!rays) continue;
    if (nd.count == 0) {
      stack[sp++] = {nd.right, rays};
      stack[sp++] = {nd.left, rays};
      continue;
    }
    for (int k = nd.first; k < nd.first + nd.count; ++k) {
      const TriPoints tp = points(prims_[k]);
      for (std::uint64_t m = rays & open; m; m &= m - 1) {
        const int j = __builtin_ctzll(m);
        if (openRayHitsTriangle(tp, r, dirs + 3 * j)) {
          result |= std::uint64_t{1} << j;
          open &= ~(std::uint64_t{1} << j);
        }
      }
    }
  }
  return result;
}

}  // namespace dismantle::cspace
