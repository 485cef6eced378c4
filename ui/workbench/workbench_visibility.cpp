// What the view shows of the assembly (issue 21): hide / isolate / show all, the section plane
// and the parallel projection, as CAD users expect them. Only the view changes: the problem, the
// plan and the workspace do not depend on what is hidden or cut away.
#include <imgui.h>

#include <algorithm>

#include "ui/plan/balloon_layout.h"
#include "ui/plan/label_drawing.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {

void Workbench::setHidden(const std::vector<int>& parts, bool othersHidden) {
  if (!doc_.hasModel()) return;
  // Hide: the others keep their state. Isolate: every other part is hidden, these are shown.
  if (othersHidden) hidden_.assign(std::size_t(doc_.partCount()), 1);
  else hidden_.resize(std::size_t(doc_.partCount()), 0);
  for (int p : parts)
    if (p >= 0 && p < doc_.partCount()) hidden_[std::size_t(p)] = othersHidden ? 0 : 1;
  // A hidden part cannot stay selected: nothing on screen would show what an edit applies to.
  std::erase_if(selection_, [&](int p) { return partHidden(p); });
  syncPartitionSelection();
  sceneDirty_ = true;
}

void Workbench::hideParts(const std::vector<int>& parts) { setHidden(parts, false); }

void Workbench::isolateParts(const std::vector<int>& parts) {
  if (!parts.empty()) setHidden(parts, true);
}

void Workbench::showAllParts() {
  hidden_.clear();
  sceneDirty_ = true;
}

bool Workbench::partHidden(int part) const {
  return part >= 0 && std::size_t(part) < hidden_.size() && hidden_[std::size_t(part)] != 0;
}

int Workbench::hiddenCount() const { return int(std::count(hidden_.begin(), hidden_.end(), char(1))); }

void Workbench::setSection(const Section& s) {
  section_ = s;
  section_.axis = std::clamp(s.axis, -1, 2);
  section_.position = std::clamp(s.position, 0.0, 1.0);
  sceneDirty_ = true;
}

void Workbench::applySection() {
  Eigen::Vector4f plane = Eigen::Vector4f::Zero();
  if (doc_.hasModel() && section_.axis >= 0) {
    const Aabb& box = doc_.assembly->bbox;
    const int a = section_.axis;
    const double cut = box.lo[a] + section_.position * (box.hi[a] - box.lo[a]);
    // Keeps x_a >= cut (flip: x_a <= cut); the zero vector would show everything.
    const float sign = section_.flip ? -1.0f : 1.0f;
    plane[a] = sign;
    plane[3] = -sign * float(cut);
  }
  scene_->setSectionPlane(plane);
}

void Workbench::drawLabels(const Rect& view) {
  labels_.clear();
  if (!showLabels_ || !doc_.plan || animationOn_) return;
  // Where the parts are drawn (appearance_: the explosion preview's offsets as rebuildScene set
  // them), so the layout is not computed again each frame.
  labels_ = stepLabels(doc_.plan->plan(), doc_.plan->planner().tree(), *doc_.assembly, appearance_, camera_, view.w, view.h,
                       /*withNames=*/true);
  const LabelMetrics m = currentLabelMetrics();
  if (const auto drawn = shownRects(*doc_.assembly, appearance_, camera_, view.w, view.h))
    placeBalloons(labels_, *drawn, view.w, view.h, m.charWidth, m.lineHeight);
  else
    spreadLabels(labels_, m.charWidth, m.lineHeight);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(ImVec2(view.x, view.y), ImVec2(view.x + view.w, view.y + view.h), true);
  drawScreenLabels(*dl, view.x, view.y, labels_);
  dl->PopClipRect();
}

void Workbench::setOrthographic(bool on) {
  camera_.orthographic = on;
  planningCamera_.orthographic = on;  // the planning view gets it back after the animation view
  sceneDirty_ = true;
}

}  // namespace dismantle::ui
