#pragma once
// The removal actions evaluated per part (SPEC §3.4, thesis §3.3.5.2–3): which directions a part
// is tested along and which perpendicular pairs form its dual translations. The blockers are
// filled later by the blocking stage; prepareActions (declared in stages.h) uses these helpers.
//
// Deterministic order (the store, the JSON and the planner's tie-breaking rely on it):
//   directions  +x, −x, +y, −y, +z, −z; then +a0, −a0, +a1, −a1, +a2, −a2 for the group's principal
//               axes a0..a2 (PartGroup::principalAxes columns); then the user's directions in the
//               order given (normalised). A direction within kDirectionAngleTolerance of an
//               earlier one is dropped (the earlier, e.g. the exact world axis, is kept).
//   singular    one S(d) per direction, same order.
//   dual        (1) every ordered pair (p, s), p ⊥ s, of world axes, p outer, s inner, both in
//               direction order (24); (2) likewise over the principal axes (24 unless they
//               coincide with the world axes); (3) for each user direction u in order and each
//               direction d in direction order with d ⊥ u: (u, d) then (d, u). A pair that is
//               already present is not repeated.
#include <utility>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/preprocess/params.h"

namespace dismantle {

// Two unit directions closer than this angle (radians) are the same; |p·s| <= sin of it is ⊥.
inline constexpr double kDirectionAngleTolerance = 1e-6;

struct DirectionSet {
  std::vector<Vec3> directions;             // unit, distinct
  std::vector<std::pair<int, int>> duals;   // (primary, secondary) indices into directions
};

// The direction set of a part whose group has the given principal axes (columns).
DirectionSet buildDirectionSet(const Mat3& principalAxes, const std::vector<Vec3>& extraDirections);

// Per part: fixed (params.fixed, params.separators, Part::fixed/separator) and separator flags.
// Throws InputError(as.file, ...) naming the first unknown part name.
struct FixedParts {
  std::vector<bool> fixed;
  std::vector<bool> separator;
};
FixedParts resolveFixedParts(const Assembly& as, const PreprocessParams& params);

}  // namespace dismantle
