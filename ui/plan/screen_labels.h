#pragma once
// Names and step numbers laid over a view (issue 21 point 9, issue 13): where a partition is drawn
// on screen — the centre of its parts' boxes, each moved by its displacement — for the
// workbench's labels (ImGui text over the 3D view) and the instructions' labels (HTML over the PNG).
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/plan/plan_types.h"
#include "engine/plan/partition_tree.h"
#include "ui/render/camera.h"
#include "ui/render/part_appearance.h"

namespace dismantle::ui {

struct ScreenLabel {
  std::string text;
  float x = 0, y = 0;              // the label's centre: pixels of a width × height view, x right, y down
  float anchorX = 0, anchorY = 0;  // what it names (where it was placed; a leader line when moved)
  // Placed over the drawing at the image's margin: the drawing left no free room for it
  // (balloon_layout.h).
  bool overParts = false;
};

// The rectangle (x0, y0, x1, y1) a label takes with its centre at (x, y): its text at `charWidth`
// a character (a wide one's, so it holds the drawn text) with the balloon's rim, a line tall.
Eigen::Vector4f labelBox(const ScreenLabel& l, float x, float y, float charWidth, float lineHeight);
bool overlapsAny(const Eigen::Vector4f& box, const std::vector<Eigen::Vector4f>& boxes);  // open rectangles

// The label at the centre of `parts` where `look` draws them (each part moved by its displacement;
// a part `look` lacks stays); false when it is behind the eye or the parts have no box.
bool placeLabel(const Assembly& as, const std::vector<int>& parts, const std::vector<PartAppearance>& look,
                const OrbitCamera& camera, float width, float height, std::string text, std::vector<ScreenLabel>& out);

// Moves labels apart so that no two overlap (issue 21 point 9: exploded parts' names piled up):
// in order, each label that would overlap one already placed goes down (then up) from where it
// is by whole lines until it is free; `charWidth` and `lineHeight` size a label's box in pixels.
void spreadLabels(std::vector<ScreenLabel>& labels, float charWidth, float lineHeight);

// One label per step of the plan's sequence, "k" (1 = removed first) or "k  name" with names.
std::vector<ScreenLabel> stepLabels(const PlanResult& plan, const PartitionTree& tree, const Assembly& as,
                                    const std::vector<PartAppearance>& look, const OrbitCamera& camera, float width,
                                    float height, bool withNames);

}  // namespace dismantle::ui
