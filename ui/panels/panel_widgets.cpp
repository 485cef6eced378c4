#include "ui/panels/panel_widgets.h"

#include <imgui.h>

#include <cstdarg>

#include "ui/workbench/workbench.h"

namespace dismantle::ui {

void colourSwatch(const Eigen::Vector4f& c) {
  const float h = ImGui::GetTextLineHeight();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x, p.y + h * 0.2f), ImVec2(p.x + h * 0.6f, p.y + h * 0.8f),
                                            ImGui::ColorConvertFloat4ToU32(ImVec4(c.x(), c.y(), c.z(), 1)), 2);
  ImGui::Dummy(ImVec2(h * 0.6f, h));
}

void partBadges(const Document& doc, int p) {
  struct Badge {
    bool on;
    const char* text;
    ImVec4 colour;
  };
  const Badge badges[] = {{doc.isRequired(p), "required", ImVec4(0.95f, 0.35f, 0.30f, 1)},
                          {doc.isSeparator(p), "separator", ImVec4(0.85f, 0.65f, 0.35f, 1)},
                          {doc.isFixed(p) && !doc.isSeparator(p), "fixed", ImVec4(0.65f, 0.70f, 0.78f, 1)}};
  float x = ImGui::GetWindowContentRegionMax().x;
  for (const Badge& b : badges) {
    if (!b.on) continue;
    x -= ImGui::CalcTextSize(b.text).x + 6;
    ImGui::SameLine(x);
    ImGui::TextColored(b.colour, "%s", b.text);
  }
}

void partFlagMenu(Workbench& wb) {
  const auto sel = wb.selection();
  if (sel.empty()) return;
  const Document& doc = wb.document();
  const bool req = doc.isRequired(sel.front()), fixed = doc.isFixed(sel.front()), sep = doc.isSeparator(sel.front());
  if (ImGui::MenuItem("Required", "R", req)) wb.setRequired(sel, !req);
  if (ImGui::MenuItem("Fixed", nullptr, fixed)) wb.setFixed(sel, !fixed);
  if (ImGui::MenuItem("Separator", nullptr, sep)) wb.setSeparator(sel, !sep);
  ImGui::Separator();
  if (ImGui::MenuItem("Fit View", "Shift+F")) wb.fitView(true);
}

bool beginPropertyTable(const char* id, int flags) {
  if (!ImGui::BeginTable(id, 2, flags | ImGuiTableFlags_SizingFixedFit)) return false;
  ImGui::TableSetupColumn("label", ImGuiTableColumnFlags_WidthFixed);  // fits the widest label
  ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
  return true;
}

void propertyRow(const char* label, const char* fmt, ...) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextDisabled("%s", label);
  ImGui::TableSetColumnIndex(1);
  va_list args;
  va_start(args, fmt);
  ImGui::TextV(fmt, args);
  va_end(args);
}

}  // namespace dismantle::ui
