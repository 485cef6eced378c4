#pragma once
// Brute-force checks of the shrinking guarantees (SPEC §3.2), independent of the shrinker's own
// acceleration and checks: generalised winding number for "inside", all triangle pairs for
// "no new self-intersections".
#include <string>

#include "engine/geometry/mesh.h"

namespace dismantle::test {

struct ShrinkCheck {
  std::size_t movedVertices = 0;
  std::size_t outsideVertices = 0;        // moved, yet winding number of the original ≤ 1/2
  std::size_t intersectingPairs = 0;      // faces sharing no vertex that meet
  std::size_t foldedStarPairs = 0;        // faces sharing one vertex that meet elsewhere
  double maxDisplacement = 0;
};

// original and shrunk have the same triangles; positions differ.
ShrinkCheck checkShrunk(const Mesh& original, const Mesh& shrunk);

// Number of intersecting pairs of faces that share no vertex (self-intersections).
std::size_t selfIntersections(const Mesh& m);

}  // namespace dismantle::test
