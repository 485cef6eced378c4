#pragma once
// How step and name labels (screen_labels.h) look, in the workbench's 3D view and in
// `render --labels` alike: a light rounded balloon with a red rim and dark red text; a label
// placed off what it names (balloon_layout.h, spreadLabels) gets a leader line from there, ending
// in a dot on it (as SolidWorks' balloons point at their part).
#include <Eigen/Core>
#include <vector>

#include "ui/plan/screen_labels.h"

struct ImDrawList;

namespace dismantle::ui {

// The sizes spreadLabels needs, from the current ImGui font: the width of a wide character and
// a line's height, in pixels.
struct LabelMetrics {
  float charWidth = 0, lineHeight = 0;
};
LabelMetrics currentLabelMetrics();

// Draws the labels, offset by (originX, originY) (the view's corner in the draw list's pixels),
// leader lines under every balloon; returns each balloon's rectangle (x0, y0, x1, y1) in the
// view's pixels, in the labels' order.
std::vector<Eigen::Vector4f> drawScreenLabels(ImDrawList& dl, float originX, float originY,
                                             const std::vector<ScreenLabel>& labels);

}  // namespace dismantle::ui
