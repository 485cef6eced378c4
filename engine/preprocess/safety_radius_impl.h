#pragma once
// The safety radius of one face (§4.1.3.1), written once for the CPU and the CUDA backend
// (DISMANTLE_HD): the distance from the face to the nearest face of the same mesh that shares no
// vertex with it, at the round's positions, needed only up to twice the travel its vertices have
// left (farther faces cannot shorten any step). Both backends walk the same tree in the same order
// with the same distance functions, so every radius is the same bit for bit.
#include <cstddef>
#include <cstdint>

#include "engine/core/hd.h"
#include "engine/geometry/bvh_walk_impl.h"
#include "engine/geometry/triangle_distance_impl.h"

namespace dismantle {

// A Bvh node (engine/geometry/bvh.h) as plain doubles, the same on the host and on the device.
struct FlatBvhNode {
  double lo[3], hi[3];
  std::uint32_t first = 0, count = 0;
};

// One shrinking round's mesh as flat arrays (host or device pointers).
struct SafetyRadiusView {
  const double* positions = nullptr;         // 3 per vertex: the round's positions
  const double* left = nullptr;              // per vertex: travel left
  const std::uint32_t* triangles = nullptr;  // 3 per face
  const double* boxes = nullptr;             // 6 per face: lo, hi at the round's positions
  const FlatBvhNode* nodes = nullptr;        // the Bvh over the face boxes
  const std::uint32_t* order = nullptr;      // its primitive order
  std::size_t vertexCount = 0, faceCount = 0, nodeCount = 0;
  double hair = 0;  // 1e-9 of the diagonal: each step is this much shorter than half the radius
};

DISMANTLE_HD inline bool shareVertex(const std::uint32_t* a, const std::uint32_t* b) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) return true;
  return false;
}

// 0 for a face none of whose vertices has travel left.
DISMANTLE_HD inline double faceSafetyRadius(const SafetyRadiusView& v, std::uint32_t f) {
  using namespace geom;
  const std::uint32_t* t = v.triangles + 3 * static_cast<std::size_t>(f);
  const double most = maxOf(maxOf(v.left[t[0]], v.left[t[1]]), v.left[t[2]]);
  if (most <= 0) return 0.0;
  const double reach = 2.0 * (most + v.hair);
  const D3 F[3] = {load3(v.positions + 3 * static_cast<std::size_t>(t[0])),
                   load3(v.positions + 3 * static_cast<std::size_t>(t[1])),
                   load3(v.positions + 3 * static_cast<std::size_t>(t[2]))};
  const double* fLo = v.boxes + 6 * static_cast<std::size_t>(f);
  const double* fHi = fLo + 3;
  double bestSq = reach * reach;
  nearestFirstWalk([&](std::uint32_t i) { return boxDistanceSq(fLo, fHi, v.nodes[i].lo, v.nodes[i].hi); },
                   [&](std::uint32_t i) { return v.nodes[i].first; }, [&](std::uint32_t i) { return v.nodes[i].count; },
                   v.order,
                   [&](std::uint32_t g) {
                     const std::uint32_t* u = v.triangles + 3 * static_cast<std::size_t>(g);
                     const double* gLo = v.boxes + 6 * static_cast<std::size_t>(g);
                     if (shareVertex(t, u) || boxDistanceSq(fLo, fHi, gLo, gLo + 3) >= bestSq) return;
                     const D3 G[3] = {load3(v.positions + 3 * static_cast<std::size_t>(u[0])),
                                      load3(v.positions + 3 * static_cast<std::size_t>(u[1])),
                                      load3(v.positions + 3 * static_cast<std::size_t>(u[2]))};
                     bestSq = minOf(bestSq, triangleTriangleDistanceSqBelow(F, G, bestSq));
                   },
                   bestSq);
  return sqrt(bestSq);
}

}  // namespace dismantle
