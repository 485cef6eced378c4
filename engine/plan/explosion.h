#pragma once
// Explosion layout (§3.4.4.1, §4.2.4.1): layer by layer from layer 0, each partition moves along
// its removal path until its box clears the growing box BB (initially BB0) and the boxes already
// placed in the same layer, with a gap of `spacing`·L; then BB grows by the layer's boxes.
//
// Nested partitions: a child is removed after its parent, so it sits in a lower layer and is
// placed first, relative to the parent; the parent then moves with its exploded children, so its
// box is that of its parts where they are displayed (each part's box plus the offsets of the
// partitions below the parent that hold it). Displayed boxes of different sequence partitions
// never overlap, nor those of parts that stay behind (tested on nested random problems).
#include <map>
#include <vector>

#include "engine/plan/plan_types.h"

namespace dismantle {

struct ExplosionParams {
  double spacing = 0.02;  // gap between boxes, as a fraction of the assembly diameter L
};

struct ExplosionLayout {
  std::map<int, Vec3> partitionOffset;  // per sequence partition: its own displacement
  std::vector<Vec3> partOffset;         // per part: sum of the offsets of the moved partitions holding it
  Aabb bounds;                          // BB after the last layer
};

struct ExplosionInput {
  const PlanResult* plan = nullptr;
  std::map<int, Aabb> boxes;                      // per sequence partition, at its original place
  std::map<int, std::vector<int>> parts;          // per sequence partition
  // Per part, at its original place. When given, a partition's box is its parts' displayed boxes
  // (see above); else `boxes` (consistent only when no sequence partition is nested in another).
  std::vector<Aabb> partBoxes;
  int partCount = 0;
  Aabb bb0;
  double diameter = 0;
  double delta = 0;
};

ExplosionLayout layoutExplosion(const ExplosionInput& in, const ExplosionParams& params);

// The smallest t ≥ 0 at which box + t·u is clear of every obstacle (touching counts as clear).
double firstClearTravel(const Aabb& box, const Vec3& u, const std::vector<Aabb>& obstacles);

}  // namespace dismantle
