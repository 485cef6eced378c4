#pragma once
// Where balloons go (issue 21 point 9: labels laid on the parts hid them, and SolidWorks'
// exploded views put their balloons beside the parts with leader lines): each label moves out
// beside what is drawn — to a column left of it for a partition left of its middle, right of it
// for the others, at the height of what it names, pushed down below the one above it in its column
// (so that leader lines keep their order) and up from the view's bottom edge; spreadLabels then
// parts any two that still overlap. The leader line (label_drawing.h) joins each to what it names.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "ui/plan/screen_labels.h"

namespace dismantle::ui {

// The pixel rectangle (x0, y0, x1, y1) around the box of the visible parts where `look` draws
// them; none when none of it is in front of the eye.
std::optional<Eigen::Vector4f> shownRect(const Assembly& as, const std::vector<PartAppearance>& look,
                                         const OrbitCamera& camera, float width, float height);

// `drawn`: what is shown (shownRect). The columns stay inside a width × height view, over the
// picture's outer parts where it leaves no room beside them; `charWidth` and `lineHeight` size a
// balloon as spreadLabels does.
void placeBalloons(std::vector<ScreenLabel>& labels, const Eigen::Vector4f& drawn, float width, float height,
                   float charWidth, float lineHeight);

}  // namespace dismantle::ui
