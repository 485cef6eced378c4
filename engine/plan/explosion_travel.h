#pragma once
// How far a box must travel along a ray to clear obstacles: the explosion layout's one step
// (§4.2.4.1, "moving P_A according to its removal action until no more intersections exist").
// Each obstacle blocks an open interval of travel; the box stops at the first travel in none of
// them. The screen separation (explosion_screen.h) feeds it projected boxes as well, so that a
// partition stops where it is clear in 3D and on screen at once.
#include <utility>
#include <vector>

#include "engine/geometry/types.h"

namespace dismantle {

using TravelInterval = std::pair<double, double>;  // open: (lo, hi)

// The open interval of t where box + t·u overlaps o with positive volume; empty (lo ≥ hi) if never.
TravelInterval overlapInterval(const Aabb& box, const Vec3& u, const Aabb& o);

// The smallest t ≥ 0 in none of the open intervals (t = lo touches: clear). Sorts `blocked`.
double firstFreeTravel(std::vector<TravelInterval>& blocked);

// The smallest t ≥ 0 at which box + t·u is clear of every obstacle (touching counts as clear).
double firstClearTravel(const Aabb& box, const Vec3& u, const std::vector<Aabb>& obstacles);

}  // namespace dismantle
