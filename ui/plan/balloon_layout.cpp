#include "ui/plan/balloon_layout.h"

#include <algorithm>

namespace dismantle::ui {

std::optional<Eigen::Vector4f> shownRect(const Assembly& as, const std::vector<PartAppearance>& look,
                                         const OrbitCamera& camera, float width, float height) {
  // The box around the shown parts, projected: a little looser than each part's own rectangle,
  // but eight projections a frame whatever the model's size (the workbench places its balloons
  // every frame).
  Aabb box;
  for (int p = 0; p < int(as.parts.size()) && std::size_t(p) < look.size(); ++p)
    if (look[std::size_t(p)].visible)
      box.extend(as.partBox(p).translated(look[std::size_t(p)].displacement.cast<double>()));
  return camera.screenBox(box, width, height);
}

void placeBalloons(std::vector<ScreenLabel>& labels, const Eigen::Vector4f& drawn, float width, float height,
                   float charWidth, float lineHeight) {
  constexpr float kGap = 18.0f;  // between what is drawn and a column, for the leader to show
  const float middle = 0.5f * (drawn[0] + drawn[2]), pitch = lineHeight + 6, half = 0.5f * lineHeight + 2;
  std::vector<std::size_t> columns[2];
  for (std::size_t i = 0; i < labels.size(); ++i) {
    ScreenLabel& l = labels[i];
    const float w = 0.5f * (float(l.text.size()) * charWidth + 14.0f);  // spreadLabels' box
    const float lo = w + 2, hi = std::max(lo, width - w - 2);
    const bool left = l.anchorX < middle;
    l.x = std::clamp(left ? drawn[0] - kGap - w : drawn[2] + kGap + w, lo, hi);
    columns[left ? 0 : 1].push_back(i);
  }
  // Down each column in the order of what they name, each at its height or just below the one
  // above, then back up from the bottom edge: the leader lines keep their order and do not cross.
  for (std::vector<std::size_t>& c : columns) {
    std::stable_sort(c.begin(), c.end(), [&](std::size_t a, std::size_t b) { return labels[a].anchorY < labels[b].anchorY; });
    float y = -1e30f;
    for (std::size_t i : c) y = labels[i].y = std::max(labels[i].anchorY, y + pitch);
    y = height - half;
    for (auto it = c.rbegin(); it != c.rend(); ++it) y = labels[*it].y = std::min(labels[*it].y, y), y -= pitch;
  }
  // Columns that the view's edges pushed together: apart all the same.
  spreadLabels(labels, charWidth, lineHeight);
}

}  // namespace dismantle::ui
