#pragma once
// Screen separation of exploded partitions (issue 21 point 9), beyond the thesis: §3.4.4.1 and
// §4.2.4.1 keep the moved boxes apart in 3D only, so a partition that clears the growing box BB
// at another depth than a neighbour can still cover it in the picture (the press's platen drawn
// inside the exploded crosshead). For the one view an explosion is laid out for (its default
// camera), a partition may travel further along its own removal direction until its projected
// box clears the projected boxes of the partitions placed before it; the layout bounds that
// extra travel, so a partition moving (nearly) towards the eye, which no travel can get clear,
// keeps its 3D place.
//
// The camera that draws is a perspective one, framed on the layout afterwards, so where it stands
// is not known while laying out. What is known is its orientation and that it shows every part:
// a shown point p has |x|/D ≤ sx across and |y|/D ≤ sy up (x, y its offset from the optical axis,
// D its depth from the eye; sx, sy the tangents of the half field of view). For two points a, b
// whose parallel projections are apart by g along the screen's x (x_b − x_a ≥ g), their
// perspective images, scaled by d/D to the target's plane, differ by
//   x_b d/D_b − x_a d/D_a = (d/D_b)·(x_b − x_a + (x_a/D_a)(D_a − D_b)) ≥ (d/D_b)·(g − sx·|D_a − D_b|),
// so boxes whose parallel projections are apart by more than sx times the largest depth
// difference between their points are apart with every such camera, wherever it stands and
// however far (the same along y with sy). The screen gap therefore grows with that depth
// difference: parts side by side at one depth keep the plain gap, parts at different depths more.
#include <vector>

#include "engine/plan/explosion_travel.h"

namespace dismantle {

// The view's screen axes: unit, orthogonal, both across the viewing direction.
struct ExplosionView {
  Vec3 right = Vec3::UnitX(), up = Vec3::UnitY();
  // For a perspective camera of this orientation that shows every part: the most |x|/D and |y|/D
  // of a shown point (see above). 0, 0: a parallel projection.
  double spreadX = 0, spreadY = 0;
  Vec3 forward() const;  // into the screen: right × forward = up
};

// A box's screen box: x along `right`, y along `up` (its projected rectangle in a parallel
// projection), z along forward() (the depths its points span).
Aabb screenRect(const Aabb& box, const ExplosionView& view);
// A 3D motion u in the same axes.
Vec3 screenMotion(const Vec3& u, const ExplosionView& view);

// Appends the open intervals of travel t where `box` (a screen box) moved by t·w overlaps `other`
// on screen, each grown by `gap` plus the view's spread times the largest depth difference
// between their points (above). That margin is piecewise linear in t, with one break where their
// depth centres pass, so the blocked set is an interval on each side of it: at most two
// (merged into one where they meet there).
void screenOverlapIntervals(const Aabb& box, const Vec3& w, const Aabb& other, double gap, const ExplosionView& view,
                            std::vector<TravelInterval>& out);

// The projected displayed boxes of the partitions placed so far. A placed partition carries its
// exploded children along (nested partitions, explosion.h): they never block it, and once it is
// placed its record, which holds theirs, stands for them.
class ScreenRecord {
 public:
  ScreenRecord(const ExplosionView& view, int partCount) : view_(view), recordsOfPart_(std::size_t(partCount)) {}

  // Marks the records nested in the partition of `parts` (those holding one of its parts), for
  // the next blockedTravel and place.
  void select(const std::vector<int>& parts);
  // Appends, for `box` travelling along unit u, the open intervals of travel where its screen
  // box overlaps that of an unmarked record or of `start` (where the partition was before it
  // moved: it should stand clear of what it left, not only of its neighbours), apart by `gap`
  // as screenOverlapInterval says, each that ends by `limit` (the others no travel within the
  // bound clears, so they are not waited for).
  void blockedTravel(const Aabb& box, const Aabb& start, const Vec3& u, double gap, double limit,
                     std::vector<TravelInterval>& out) const;
  // Records the selected partition where it ends (`shown`, its displayed box), in place of the
  // marked records.
  void place(const std::vector<int>& parts, const Aabb& shown);

 private:
  ExplosionView view_;
  std::vector<Aabb> rects_;                        // per record, its displayed box's screen box (empty: replaced)
  std::vector<int> mark_;                          // per record, the select() round that marked it
  std::vector<std::vector<int>> recordsOfPart_;    // per part, the records holding it
  std::vector<int> marked_;
  int round_ = 0;
};

}  // namespace dismantle
