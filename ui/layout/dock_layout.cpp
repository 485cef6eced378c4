#include "ui/layout/dock_layout.h"

#include <imgui.h>

#include <algorithm>
#include <nlohmann/json.hpp>

namespace dismantle::ui {
namespace {

constexpr float kSplitter = 5.0f;
constexpr float kMinRegion = 140.0f;
constexpr ImGuiWindowFlags kFixedWindow = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                                          ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                          ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;

// A draggable bar between a region and the viewport; returns the drag delta along its axis.
float splitter(const char* id, Rect r, bool vertical) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
  ImGui::SetNextWindowBgAlpha(0.0f);
  float delta = 0;
  ImGui::Begin(id, nullptr, kFixedWindow & ~ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::InvisibleButton("##bar", ImVec2(r.w, r.h));
  const bool hot = ImGui::IsItemHovered() || ImGui::IsItemActive();
  if (hot) ImGui::SetMouseCursor(vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
  if (ImGui::IsItemActive()) delta = vertical ? ImGui::GetIO().MouseDelta.x : ImGui::GetIO().MouseDelta.y;
  const ImU32 colour = ImGui::GetColorU32(hot ? ImGuiCol_SeparatorHovered : ImGuiCol_Separator);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  if (vertical)
    dl->AddLine(ImVec2(r.x + r.w * 0.5f, r.y), ImVec2(r.x + r.w * 0.5f, r.y + r.h), colour, hot ? 2.0f : 1.0f);
  else
    dl->AddLine(ImVec2(r.x, r.y + r.h * 0.5f), ImVec2(r.x + r.w, r.y + r.h * 0.5f), colour, hot ? 2.0f : 1.0f);
  ImGui::End();
  ImGui::PopStyleVar(3);
  return delta;
}

void drawRegion(DockLayout& layout, DockEdge edge, Rect r, const std::function<std::string(const std::string&)>& title,
                const std::function<void(const std::string&)>& draw) {
  DockRegion& region = layout.region(edge);
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h));
  const std::string windowId = std::string("##dock-") + edgeName(edge);
  ImGui::Begin(windowId.c_str(), nullptr, kFixedWindow);
  std::string moveId;
  DockEdge moveTo = edge;
  if (ImGui::BeginTabBar("tabs", ImGuiTabBarFlags_Reorderable | ImGuiTabBarFlags_FittingPolicyScroll)) {
    for (const std::string& id : region.tabs) {
      const std::string label = title(id) + "###" + id;
      const ImGuiTabItemFlags flags = region.active == id && region.selectRequested ? ImGuiTabItemFlags_SetSelected : 0;
      const bool open = ImGui::BeginTabItem(label.c_str(), nullptr, flags);
      if (ImGui::BeginPopupContextItem()) {
        ImGui::TextDisabled("Dock %s", title(id).c_str());
        ImGui::Separator();
        for (DockEdge e : {DockEdge::Left, DockEdge::Right, DockEdge::Bottom})
          if (e != edge && ImGui::MenuItem((std::string("Move to ") + edgeName(e)).c_str())) moveId = id, moveTo = e;
        ImGui::EndPopup();
      }
      if (open) {
        // While a tab was asked for, the tab open until ImGui switches must not take it back.
        if (!region.selectRequested || region.active == id) region.active = id, region.selectRequested = false;
        ImGui::BeginChild("body", ImVec2(0, 0), false);
        draw(id);
        ImGui::EndChild();
        ImGui::EndTabItem();
      }
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
  if (!moveId.empty()) layout.move(moveId, moveTo);
}

}  // namespace

const char* edgeName(DockEdge edge) {
  switch (edge) {
    case DockEdge::Left:
      return "left";
    case DockEdge::Right:
      return "right";
    case DockEdge::Bottom:
      return "bottom";
  }
  return "?";
}

DockLayout::DockLayout() {
  region(DockEdge::Left).size = 310;
  region(DockEdge::Right).size = 360;
  region(DockEdge::Bottom).size = 230;
}

void DockLayout::reconcile(const std::vector<std::pair<std::string, DockEdge>>& panels) {
  auto known = [&](const std::string& id) {
    return std::any_of(panels.begin(), panels.end(), [&](const auto& p) { return p.first == id; });
  };
  for (DockRegion& r : regions) {
    r.tabs.erase(std::remove_if(r.tabs.begin(), r.tabs.end(), [&](const std::string& id) { return !known(id); }),
                 r.tabs.end());
    if (std::find(r.tabs.begin(), r.tabs.end(), r.active) == r.tabs.end())
      r.active = r.tabs.empty() ? "" : r.tabs.front();
  }
  for (const auto& panel : panels) {
    // Not a structured binding: clang 14 (the fuzz build, tests/fuzz) cannot capture one in a lambda.
    const auto& id = panel.first;
    const auto& edge = panel.second;
    const bool placed = std::any_of(regions.begin(), regions.end(), [&](const DockRegion& r) {
      return std::find(r.tabs.begin(), r.tabs.end(), id) != r.tabs.end();
    });
    if (placed) continue;
    region(edge).tabs.push_back(id);
    if (region(edge).active.empty()) region(edge).active = id;
  }
  // The remembered tabs are to open first (ImGui would open each bar's first tab).
  for (DockRegion& r : regions) r.selectRequested = !r.active.empty();
}

void DockLayout::move(const std::string& panel, DockEdge to) {
  for (DockRegion& r : regions) {
    r.tabs.erase(std::remove(r.tabs.begin(), r.tabs.end(), panel), r.tabs.end());
    if (r.active == panel) r.active = r.tabs.empty() ? "" : r.tabs.front();
  }
  region(to).tabs.push_back(panel);
  region(to).active = panel;
  region(to).hidden = false;
  region(to).selectRequested = true;
}

bool DockLayout::show(const std::string& panel) {
  for (DockRegion& r : regions)
    if (std::find(r.tabs.begin(), r.tabs.end(), panel) != r.tabs.end()) {
      r.active = panel;
      r.hidden = false;
      r.selectRequested = true;
      return true;
    }
  return false;
}

nlohmann::json DockLayout::toJson() const {
  nlohmann::json j;
  for (DockEdge e : {DockEdge::Left, DockEdge::Right, DockEdge::Bottom}) {
    const DockRegion& r = region(e);
    j[edgeName(e)] = {{"tabs", r.tabs}, {"active", r.active}, {"size", r.size}, {"hidden", r.hidden}};
  }
  return j;
}

DockLayout DockLayout::fromJson(const nlohmann::json& j) {
  DockLayout layout;
  for (DockEdge e : {DockEdge::Left, DockEdge::Right, DockEdge::Bottom}) {
    if (!j.contains(edgeName(e))) continue;
    const nlohmann::json& r = j[edgeName(e)];
    DockRegion& region = layout.region(e);
    region.tabs.clear();
    for (const auto& t : r.value("tabs", nlohmann::json::array()))
      if (t.is_string()) region.tabs.push_back(t.get<std::string>());
    region.active = r.value("active", std::string());
    region.size = std::clamp(r.value("size", region.size), kMinRegion, 4000.0f);
    region.hidden = r.value("hidden", false);
  }
  return layout;
}

Rect drawDockLayout(DockLayout& layout, Rect area, const std::function<std::string(const std::string&)>& title,
                    const std::function<void(const std::string&)>& draw) {
  DockRegion& left = layout.region(DockEdge::Left);
  DockRegion& right = layout.region(DockEdge::Right);
  DockRegion& bottom = layout.region(DockEdge::Bottom);
  const bool showLeft = !left.hidden && !left.tabs.empty();
  const bool showRight = !right.hidden && !right.tabs.empty();
  const bool showBottom = !bottom.hidden && !bottom.tabs.empty();
  // Keep at least a usable viewport whatever the saved sizes say.
  const float maxSide = std::max(kMinRegion, (area.w - 200.0f) / 2.0f);
  left.size = std::clamp(left.size, kMinRegion, maxSide);
  right.size = std::clamp(right.size, kMinRegion, maxSide);
  bottom.size = std::clamp(bottom.size, 80.0f, std::max(80.0f, area.h - 160.0f));
  const float lw = showLeft ? left.size : 0, rw = showRight ? right.size : 0;
  const float bh = showBottom ? bottom.size : 0;
  const float gl = showLeft ? kSplitter : 0, gr = showRight ? kSplitter : 0, gb = showBottom ? kSplitter : 0;
  Rect viewport{area.x + lw + gl, area.y, area.w - lw - rw - gl - gr, area.h - bh - gb};
  if (showLeft) {
    drawRegion(layout, DockEdge::Left, {area.x, area.y, lw, area.h}, title, draw);
    left.size += splitter("##split-left", {area.x + lw, area.y, kSplitter, area.h}, true);
  }
  if (showRight) {
    drawRegion(layout, DockEdge::Right, {area.x + area.w - rw, area.y, rw, area.h}, title, draw);
    right.size -= splitter("##split-right", {area.x + area.w - rw - kSplitter, area.y, kSplitter, area.h}, true);
  }
  if (showBottom) {
    drawRegion(layout, DockEdge::Bottom, {viewport.x, viewport.y + viewport.h + gb, viewport.w, bh}, title, draw);
    bottom.size -= splitter("##split-bottom", {viewport.x, viewport.y + viewport.h, viewport.w, kSplitter}, false);
  }
  return viewport;
}

}  // namespace dismantle::ui
