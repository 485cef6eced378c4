#pragma once
// Explosion layout (§3.4.4.1, §4.2.4.1): layer by layer from layer 0, each partition moves along
// its removal path until its box clears the growing box BB (initially BB0) and the boxes already
// placed in the same layer, with a gap; then BB grows by the layer's boxes.
//
// Beyond the thesis (issue 21 point 9: the crate's cargo boxes stacked a hairline apart, AS1's
// nut a hair off its bracket, the press's platen drawn inside the crosshead):
//  - the gap is not only `spacing`·L of the whole assembly but at least `ownSpacing` times the
//    partition's own breadth, so a part stands apart from what it left by a distance an eye
//    relates to its size (explosionGap);
//  - with a `view`, each partition may travel further along its own direction until its projected
//    box clears, on screen, its own start and those of the partitions placed before it by
//    `screenSpacing`·L (explosion_screen.h), travelling at most `screenTravel`·L more than the 3D
//    rule asks. With the view's spread (a perspective camera's field of view) the gap on screen
//    grows with the depth between the two boxes, so that a perspective camera, which draws nearer
//    parts larger, does not bring parts at different depths together again (AS1's nuts under
//    its plate did in a parallel layout), wherever it stands as long as it shows them all.
// Both only lengthen the last leg of a partition's path, so every 3D invariant of the thesis rule
// holds as before.
//
// Nested partitions: a child is removed after its parent, so it sits in a lower layer and is
// placed first, relative to the parent; the parent then moves with its exploded children, so its
// box is that of its parts where they are displayed (each part's box plus the offsets of the
// partitions below the parent that hold it). Displayed boxes of different sequence partitions
// never overlap, nor those of parts that stay behind (tested on nested random problems).
#include <map>
#include <optional>
#include <vector>

#include "engine/plan/explosion_screen.h"
#include "engine/plan/explosion_travel.h"
#include "engine/plan/plan_types.h"

namespace dismantle {

struct ExplosionParams {
  double spacing = 0.02;     // the thesis gap between boxes, as a fraction of the assembly diameter L
  double ownSpacing = 1.0;   // the gap is at least this times the partition's breadth (explosionGap)
  std::optional<ExplosionView> view;  // the view it is drawn in: moved partitions kept apart on screen
  double screenSpacing = 0.02;  // the gap between projected boxes, as a fraction of L
  double screenTravel = 1.0;    // the most extra travel, as a fraction of L, that screen separation adds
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

// The gap a partition with this box keeps from what it clears: max(spacing·L, ownSpacing·breadth),
// the breadth being the median of the box's three sizes. Not its length along the direction it
// leaves: that left a nut or a washer leaving through its face (AS1's nut_1, 3 thick, 15 × 20
// across) a hair off what it left, and sent a spindle leaving along its axis its whole length
// away; the breadth is how large a part looks whichever way it leaves, less its longest extent
// (a long rod looks as thick as it is).
double explosionGap(const Aabb& box, const ExplosionParams& params, double diameter);

}  // namespace dismantle
