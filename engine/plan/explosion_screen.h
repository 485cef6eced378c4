#pragma once
// Screen separation of exploded partitions (issue 21 point 9), beyond the thesis: §3.4.4.1 and
// §4.2.4.1 keep the moved boxes apart in 3D only, so a partition that clears the growing box BB
// at another depth than a neighbour can still cover it in the picture (the press's platen drawn
// inside the exploded crosshead). For the one view an explosion is laid out for (its default
// camera), a partition may travel further along its own removal direction until its projected
// box clears the projected boxes of the partitions placed before it; the layout bounds that
// extra travel, so a partition moving (nearly) towards the eye, which no travel can get clear,
// keeps its 3D place.
#include <vector>

#include "engine/plan/explosion_travel.h"

namespace dismantle {

// A parallel projection's screen axes: unit, orthogonal, both across the viewing direction.
struct ExplosionView {
  Vec3 right = Vec3::UnitX(), up = Vec3::UnitY();
};

// A box's projected rectangle as a box: x along `right`, y along `up`, z in [0, 1], so that
// overlapInterval works on screen for a motion whose z is 0 (screenMotion).
Aabb screenRect(const Aabb& box, const ExplosionView& view);
// The screen motion of a 3D motion u: (u·right, u·up, 0).
Vec3 screenMotion(const Vec3& u, const ExplosionView& view);

// The projected displayed boxes of the partitions placed so far. A placed partition carries its
// exploded children along (nested partitions, explosion.h): they never block it, and once it is
// placed its record, which holds theirs, stands for them.
class ScreenRecord {
 public:
  ScreenRecord(const ExplosionView& view, int partCount) : view_(view), recordsOfPart_(std::size_t(partCount)) {}

  // Marks the records nested in the partition of `parts` (those holding one of its parts), for
  // the next blockedTravel and place.
  void select(const std::vector<int>& parts);
  // Appends, for `box` travelling along unit u, the open intervals of travel where its projected
  // rectangle, grown by `gap` on screen, overlaps that of an unmarked record or of `start` (where
  // the partition was before it moved: it should stand clear of what it left, not only of its
  // neighbours), each that ends by `limit` (the others no travel within the bound clears, so
  // they are not waited for).
  void blockedTravel(const Aabb& box, const Aabb& start, const Vec3& u, double gap, double limit,
                     std::vector<TravelInterval>& out) const;
  // Records the selected partition where it ends (`shown`, its displayed box), in place of the
  // marked records.
  void place(const std::vector<int>& parts, const Aabb& shown);

 private:
  ExplosionView view_;
  std::vector<Aabb> rects_;                        // per record, its projected displayed box (empty: replaced)
  std::vector<int> mark_;                          // per record, the select() round that marked it
  std::vector<std::vector<int>> recordsOfPart_;    // per part, the records holding it
  std::vector<int> marked_;
  int round_ = 0;
};

}  // namespace dismantle
