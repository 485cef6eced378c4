#include "ui/plan/label_drawing.h"

#include <imgui.h>

namespace dismantle::ui {

LabelMetrics currentLabelMetrics() { return {ImGui::CalcTextSize("m").x, ImGui::GetTextLineHeight()}; }

std::vector<Eigen::Vector4f> drawScreenLabels(ImDrawList& dl, float originX, float originY,
                                             const std::vector<ScreenLabel>& labels) {
  const ImU32 rim = IM_COL32(170, 40, 40, 255), leader = IM_COL32(170, 40, 40, 200);
  for (const ScreenLabel& l : labels)  // leader lines from what a moved label names, under the balloons
    if (l.y != l.anchorY || l.x != l.anchorX) {
      const ImVec2 anchor(originX + l.anchorX, originY + l.anchorY);
      dl.AddLine(anchor, ImVec2(originX + l.x, originY + l.y), leader, 1.0f);
      dl.AddCircleFilled(anchor, 2.5f, rim);
    }
  std::vector<Eigen::Vector4f> rects;
  for (const ScreenLabel& l : labels) {
    const ImVec2 size = ImGui::CalcTextSize(l.text.c_str());
    const ImVec2 at(originX + l.x - 0.5f * size.x, originY + l.y - 0.5f * size.y);
    const ImVec2 lo(at.x - 6, at.y - 2), hi(at.x + size.x + 6, at.y + size.y + 2);
    dl.AddRectFilled(lo, hi, IM_COL32(250, 250, 250, 225), 8.0f);
    dl.AddRect(lo, hi, rim, 8.0f);
    dl.AddText(at, IM_COL32(120, 20, 20, 255), l.text.c_str());
    rects.emplace_back(lo.x - originX, lo.y - originY, hi.x - originX, hi.y - originY);
  }
  return rects;
}

}  // namespace dismantle::ui
