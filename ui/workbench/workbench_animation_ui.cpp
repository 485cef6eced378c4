// The animation view's ImGui parts (thesis §4.2.5): the strip of phase snapshots under the 3D
// view (click one to preview its phase), the line saying which phase is shown and which keys do
// what (and how deep the phase's motions pass into the original meshes, issue 20), and the names
// on the close-up insets the renderer drew into the view.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "ui/workbench/animation_view.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {
namespace {

ImTextureID textureId(GLuint texture) { return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture)); }

}  // namespace

void Workbench::drawAnimationOverlay(const Rect& view) {
  animationView_ = view;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const AnimationPhase* ph = animation_->current();
  if (!ph) return;
  // Which phase, what it does, and the keys.
  char line[256];
  const bool animating = animation_->stage() == AnimationView::Stage::Animating;
  std::snprintf(line, sizeof line, "Phase %d (of 0-%d)  -  %zu partition%s removed  -  %s", animation_->phase(),
                animation_->phaseCount() - 1, ph->actors.size(), ph->actors.size() == 1 ? "" : "s",
                animating ? "animating" : "preview");
  const char* keys = animating ? "Space / Right: confirm, next preview     Esc: leave"
                               : "Space: next preview     Right: animate     Left: previous     Esc: leave";
  // Issue 20: how deep this phase's motions pass into the original meshes (shrinking hides it).
  std::string depth;
  bool over = false;
  if (doc_.plan) {
    std::vector<int> actors;
    for (const PhaseActor& x : ph->actors) actors.push_back(x.partition);
    const StepInterference w = doc_.plan->deepestInterference(actors);
    over = w.depth > doc_.plan->meter().tolerance();
    if (w.depth > 0)
      depth = "interference with the original meshes: " + interferenceText(w, *doc_.assembly) +
              (over ? " - over the tolerance: passes only because of shrinking" : " (within the tolerance)");
  }
  const ImVec2 a = ImGui::CalcTextSize(line), b = ImGui::CalcTextSize(keys), c = ImGui::CalcTextSize(depth.c_str());
  const float boxW = std::max({a.x, b.x, c.x}) + 28, boxH = a.y + b.y + 18 + (depth.empty() ? 0 : c.y + 2);
  const ImVec2 p0(view.x + (view.w - boxW) / 2, view.y + view.h - boxH - 10);
  dl->AddRectFilled(p0, ImVec2(p0.x + boxW, p0.y + boxH), IM_COL32(18, 20, 24, 200), 4);
  dl->AddText(ImVec2(p0.x + (boxW - a.x) / 2, p0.y + 7), IM_COL32(240, 242, 245, 255), line);
  if (!depth.empty())
    dl->AddText(ImVec2(p0.x + (boxW - c.x) / 2, p0.y + 9 + a.y), over ? IM_COL32(255, 158, 64, 255) : IM_COL32(200, 204, 210, 255),
                depth.c_str());
  dl->AddText(ImVec2(p0.x + (boxW - b.x) / 2, p0.y + 9 + a.y + (depth.empty() ? 0 : c.y + 2)), IM_COL32(170, 176, 186, 255), keys);
  // Names on the close-ups, in the red of their frames.
  const auto& results = animation_->cues().results();
  int k = 0;
  for (std::size_t i = 0; i < results.size() && i < ph->actors.size(); ++i) {
    if (!results[i].inset) continue;
    const Eigen::Vector4f r = insetRect(k++, int(view.w), int(view.h));
    const std::string name = doc_.plan ? doc_.plan->label(ph->actors[i].partition) : "";
    const ImVec2 size = ImGui::CalcTextSize(name.c_str());
    const ImVec2 t(view.x + r.x() + 2, view.y + r.y() + r.w() + 2 - size.y - 6);
    dl->AddRectFilled(ImVec2(t.x - 2, t.y - 2), ImVec2(t.x + size.x + 8, t.y + size.y + 4), IM_COL32(200, 30, 25, 235));
    dl->AddText(ImVec2(t.x + 3, t.y), IM_COL32(255, 255, 255, 255), name.c_str());
  }
}

void Workbench::drawAnimationStrip(const Rect& strip) {
  stripRect_ = strip;
  snapshotRects_.clear();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(ImVec2(strip.x, strip.y), ImVec2(strip.x + strip.w, strip.y + strip.h), IM_COL32(24, 26, 30, 255));
  dl->AddLine(ImVec2(strip.x, strip.y), ImVec2(strip.x + strip.w, strip.y), IM_COL32(60, 64, 72, 255));
  const PhaseSnapshots& shots = animation_->snapshots();
  const float sw = float(PhaseSnapshots::kWidth), sh = float(PhaseSnapshots::kHeight), gap = 10, pad = 8;
  ImGui::SetCursorScreenPos(ImVec2(strip.x, strip.y + 1));
  // A child window so a long plan scrolls sideways instead of running off the strip.
  ImGui::BeginChild("##phase-strip", ImVec2(strip.w, strip.h - 1), false, ImGuiWindowFlags_HorizontalScrollbar);
  ImDrawList* cl = ImGui::GetWindowDrawList();
  for (std::size_t k = 0; k < shots.size() && int(k) < animation_->phaseCount(); ++k) {
    const ImVec2 p(ImGui::GetWindowPos().x + pad + float(k) * (sw + gap) - ImGui::GetScrollX(),
                   ImGui::GetWindowPos().y + pad);
    ImGui::SetCursorScreenPos(p);
    ImGui::PushID(int(k));
    if (ImGui::InvisibleButton("##snapshot", ImVec2(sw, sh + 20))) selectPhase(int(k));
    const bool hovered = ImGui::IsItemHovered();
    ImGui::PopID();
    snapshotRects_.push_back(Rect{p.x, p.y, sw, sh});
    cl->AddImage(textureId(shots.texture(k)), p, ImVec2(p.x + sw, p.y + sh), ImVec2(0, 1), ImVec2(1, 0));
    const bool selected = int(k) == animation_->phase();
    const ImU32 frame = selected  ? IM_COL32(64, 200, 255, 255)
                        : hovered ? IM_COL32(150, 156, 166, 255)
                                  : IM_COL32(70, 74, 82, 255);
    cl->AddRect(ImVec2(p.x - 1, p.y - 1), ImVec2(p.x + sw + 1, p.y + sh + 1), frame, 0, 0, selected ? 3.0f : 1.0f);
    char label[64];
    std::snprintf(label, sizeof label, "phase %zu  (%zu)", k, animation_->phases()[k].actors.size());
    cl->AddText(ImVec2(p.x + 2, p.y + sh + 4), selected ? IM_COL32(235, 240, 245, 255) : IM_COL32(160, 166, 176, 255),
                label);
  }
  ImGui::SetCursorPos(ImVec2(pad + float(shots.size()) * (sw + gap), 0));  // the scrolled width
  ImGui::Dummy(ImVec2(1, 1));
  ImGui::EndChild();
}

}  // namespace dismantle::ui
