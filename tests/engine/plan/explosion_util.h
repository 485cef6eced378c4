#pragma once
// What the explosion tests look at in a layout (explosion.h): where a sequence partition is drawn
// and, for screen separation (explosion_screen.h), the picture of a perspective camera of the
// view's orientation, clipped to what it shows, so that zoomed-in cameras, whose frusta cut
// through parts, are judged by what is on screen.
#include <array>
#include <optional>
#include <vector>

#include "engine/plan/explosion.h"
#include "engine/plan/planner.h"

namespace dismantle::test {

// Where each sequence partition is drawn: its parts' boxes, each moved by the part's offset.
Aabb shownBox(const Planner& p, int x, const ExplosionLayout& lay);
bool nestedIn(const Planner& p, int x, int y);  // x is y or below it

// A rectangle on the picture: x0, y0, x1, y1.
using Rect = std::array<double, 4>;
bool apartRects(const Rect& a, const Rect& b);  // touching counts as apart

// A perspective camera of the view's orientation: its eye, looking along view.forward(), showing
// the points with |x|/D <= tanX across and |y|/D <= tanY up (D the depth from the eye).
struct Perspective {
  Vec3 eye;
  ExplosionView view;
  double tanX = 1, tanY = 1;
  // The box's visible part's rectangle on the plane at depth 1 (the box clipped to the view's
  // frustum); none when none of it is in view.
  std::optional<Rect> visibleRect(const Aabb& b) const;
};

// The camera (tanX, tanY) that frames every point, its axis through `target`, `farther` times
// as far as the nearest that shows them all (under 1: zoomed in, showing only some).
Perspective framing(const std::vector<Vec3>& points, const ExplosionView& v, double tanX, double tanY,
                    const Vec3& target, double farther);

// The corners of every part's box where the layout draws it.
std::vector<Vec3> drawnCorners(const Planner& p, const ExplosionLayout& lay, Aabb& all);

// Pairs of moved partitions (neither nested in the other), and moved partitions and their start,
// whose visible parts cover one another in this camera's picture; `pairs` counts the pairs looked
// at. `skip`: partitions left out (those that no travel gets clear in this view).
int perspectiveOverlaps(const Planner& p, const PlanResult& r, const ExplosionLayout& lay, const Perspective& cam,
                        int& pairs, const std::vector<int>& skip = {});

}  // namespace dismantle::test
