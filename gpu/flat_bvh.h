#pragma once
// A flat bounding-volume hierarchy over the primitives of one C-space obstacle, in the layout the
// CUDA kernels read (plain structs, indices relative to the obstacle). Built on the host with a
// median split (like CSpaceObject's own); the node boxes are rounded, so traversal pads them as
// the CPU reference does, and a different tree never changes an answer (anyHit is "some
// primitive is hit", firstBlockedStop a minimum over primitives).
#include <cstdint>
#include <vector>

#include "engine/preprocess/cspace/cspace_object.h"

namespace dismantle::gpu {

struct FlatNode {
  double lo[3], hi[3];
  std::int32_t left;   // inner: children left and left + 1; leaf: -1
  std::int32_t first;  // leaf: prims[first, first + count)
  std::int32_t count;  // 0 for inner nodes
  std::int32_t pad_;
};

struct FlatPrim {
  std::uint32_t b[3];  // vertex indices into B's representative
  std::uint32_t a[3];  // vertex indices into A's representative
  std::int32_t dropAxis;
  std::int32_t pad_;
};

struct FlatBvh {
  std::vector<FlatNode> nodes;  // empty when there are no primitives
  std::vector<FlatPrim> prims;  // in leaf order
};

FlatBvh buildFlatBvh(const std::vector<cspace::CPrim>& prims, const cspace::MeshTopology& a,
                     const cspace::MeshTopology& b);

}  // namespace dismantle::gpu
