#include "ui/panels/stop_strip.h"

#include <imgui.h>

#include <algorithm>

#include "ui/plan/stop_runs.h"

namespace dismantle::ui {
namespace {

constexpr float kHeight = 7.0f;
// ImGui 1.86 SliderBehaviorT: the grab of an integer slider is inset by 2 px and is at least
// GrabMinSize wide; value v sits at its centre. Mirrored here so cell k lies under "stop k".
constexpr float kGrabPadding = 2.0f;

ImU32 colourOf(StopState s) {
  switch (s) {
    case StopState::Free:
      return IM_COL32(60, 205, 90, 255);
    case StopState::Blocked:
      return IM_COL32(190, 70, 60, 255);
    case StopState::Unreachable:
      break;
  }
  return IM_COL32(60, 62, 68, 255);
}

}  // namespace

void drawStopStrip(const std::vector<StopState>& stops, int chosen) {
  if (stops.empty()) return;
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  const int n = int(stops.size());
  const float sliderW = hi.x - lo.x - 2 * kGrabPadding;
  const float grab = std::min(std::max(sliderW / float(n), ImGui::GetStyle().GrabMinSize), sliderW);
  const float usable = sliderW - grab, x0 = lo.x + kGrabPadding + grab * 0.5f;
  const float step = n > 1 ? usable / float(n - 1) : 0;
  auto centre = [&](int k) { return n > 1 ? x0 + step * float(k) : x0; };
  ImGui::Dummy(ImVec2(hi.x - lo.x, kHeight));
  const ImVec2 top = ImGui::GetItemRectMin();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float half = std::max(step * 0.5f, 0.5f);
  for (const StopRun& r : stopRuns(stops))
    dl->AddRectFilled(ImVec2(centre(r.first) - half, top.y), ImVec2(centre(r.last) + half, top.y + kHeight),
                      colourOf(r.state));
  if (chosen >= 0 && chosen < n)
    dl->AddRectFilled(ImVec2(centre(chosen) - 1, top.y - 1), ImVec2(centre(chosen) + 1, top.y + kHeight + 1),
                      IM_COL32(255, 255, 255, 255));
  if (ImGui::IsItemHovered()) {
    const float mx = ImGui::GetIO().MousePos.x;
    const int k = std::clamp(step > 0 ? int((mx - x0) / step + 0.5f) : 0, 0, n - 1);
    static const char* names[] = {"unreachable (a primary blocker is nearer)", "blocked (secondary blockers)", "free"};
    ImGui::SetTooltip("stop %d: %s\nfree stops: %s\n(with every sibling in place)", k,
                      names[int(stops[std::size_t(k)])], freeStopsText(stops).c_str());
  }
}

}  // namespace dismantle::ui
