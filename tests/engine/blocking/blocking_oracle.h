#pragma once
// An independent brute-force oracle for blocking relations, sharing no code with the engine's
// C-space method: for each ray it projects every triangle of A (moved to the ray's origin) and
// of B onto the plane perpendicular to the ray, clips each overlapping pair of projections
// (convex polygon clipping) and compares depth along the ray at the overlap's vertices: the
// depth difference is affine on the overlap, so A moving along d meets B at some t > 0 iff its
// maximum is > 0, and the first contact is max(min, 0). Long double throughout.
//
// Valid for scenes in general position (the gapped random scenes): triangles parallel to the ray
// are skipped (a contact through them alone would be a grazing, measure-zero event) and ties are
// decided in floating point.
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/preprocess/static_info.h"

namespace dismantle::test {

struct OracleActions {
  // [action][part B]
  std::vector<std::vector<SampleMask>> masks;
  std::vector<std::vector<int>> first;                     // -1: not a primary blocker
  std::vector<std::vector<std::vector<bool>>> secondary;   // [dual][B][stop]
};

// Oracle relations of movable part a against every other part (fixed parts included).
OracleActions oracleBlocking(const Assembly& as, const StaticInfo& info, int a);

}  // namespace dismantle::test
