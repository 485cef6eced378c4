#pragma once
// Does a welded triangle mesh intersect itself? The solid culling rules of the C-space
// (Li & McMains, §4.1.5.1) and SPEC §3.6's inside/outside meaning hold only for a closed,
// consistently oriented surface that does not cross or touch itself; shrinking a thin shell
// (a wing whose two sides nearly meet) or closing a tessellation's cracks can break the last
// condition, so the blocking stage checks it instead of trusting it (issue 18).
#include "engine/geometry/mesh.h"

namespace dismantle {

// A pair of triangles that meet where the mesh's connectivity does not say they do: two with no
// common vertex that meet at all (touching counts), two with a common edge folded onto each
// other (coplanar, on the same side), the same triangle twice. Not looked for: two faces of one
// vertex star overlapping (see the .cpp). Triangle indices, or {-1, -1} when there is none.
// Same rounded predicates as shrinking's own checks.
struct SelfIntersection {
  int first = -1, second = -1;
  bool found() const { return first >= 0; }
};
SelfIntersection findSelfIntersection(const Mesh& welded);

}  // namespace dismantle
