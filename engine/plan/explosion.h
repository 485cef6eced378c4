#pragma once
// Explosion layout (§3.4.4.1, §4.2.4.1): layer by layer from layer 0, each partition moves along
// its removal path until its box clears the growing box BB (initially BB0) and the boxes already
// placed in the same layer, with a gap of `spacing`·L; then BB grows by the layer's boxes.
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
  int partCount = 0;
  Aabb bb0;
  double diameter = 0;
  double delta = 0;
};

ExplosionLayout layoutExplosion(const ExplosionInput& in, const ExplosionParams& params);

// The smallest t ≥ 0 at which box + t·u is clear of every obstacle (touching counts as clear).
double firstClearTravel(const Aabb& box, const Vec3& u, const std::vector<Aabb>& obstacles);

}  // namespace dismantle
