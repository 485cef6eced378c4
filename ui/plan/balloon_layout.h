#pragma once
// Where balloons go (issue 21 point 9: labels laid on the parts hid them, and SolidWorks'
// exploded views put their balloons beside the parts with leader lines): each label moves out
// beside what is drawn — to a column left of it for a partition left of its middle, right of it
// for the others, at the height of what it names, pushed down below the one above it in its column
// (so that leader lines keep their order) and up from the view's bottom edge. The leader line
// (label_drawing.h) joins each to what it names.
//
// Every balloon stays inside the image, and none covers another. Where the column's place is
// outside the image or over a part (the drawing fills the view: no room beside it), the balloon
// goes to the nearest place that is inside and covers no part (room between exploded parts, the
// corners the drawing leaves); where the drawing leaves no such room at all, it goes to the
// image's margin on its side, over the drawing, in the first column from the edge with room for
// it, as near its height as the balloons already there allow, and is marked `overParts`.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "ui/plan/screen_labels.h"

namespace dismantle::ui {

// What a picture shows, in pixels (x0, y0, x1, y1): the rectangle around the visible parts where
// they are drawn, and each one's own (around its projected box: a little more than it covers; a
// displaced part's from its start, which its blur trail and guideline join to it).
struct ShownRects {
  Eigen::Vector4f all;
  std::vector<Eigen::Vector4f> parts;
};
// None when no visible part is in front of the eye.
std::optional<ShownRects> shownRects(const Assembly& as, const std::vector<PartAppearance>& look,
                                     const OrbitCamera& camera, float width, float height);

// In a width × height view; `charWidth` and `lineHeight` size a balloon (labelBox).
void placeBalloons(std::vector<ScreenLabel>& labels, const ShownRects& drawn, float width, float height,
                   float charWidth, float lineHeight);

}  // namespace dismantle::ui
