#pragma once
// An edge-docked layout around the 3D viewport (SPEC §5; Debian's ImGui 1.86 has no docking
// branch). Three regions — left, right, bottom — each a tab bar of panels with a resizable
// splitter towards the viewport. Panels move between regions from their tab's context menu.
// The layout (sizes, tabs, active tab) is plain data, saved with the settings.
#include <array>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace dismantle::ui {

enum class DockEdge { Left = 0, Right = 1, Bottom = 2 };
const char* edgeName(DockEdge edge);

struct DockRegion {
  std::vector<std::string> tabs;  // panel ids, in tab order
  std::string active;             // the shown tab
  float size = 300;               // width (left/right) or height (bottom) in pixels
  bool hidden = false;
  bool selectRequested = false;  // show()/move() asked for `active` to become the open tab (not saved)
};

struct DockLayout {
  std::array<DockRegion, 3> regions;

  DockLayout();  // the default arrangement
  DockRegion& region(DockEdge e) { return regions[std::size_t(e)]; }
  const DockRegion& region(DockEdge e) const { return regions[std::size_t(e)]; }
  // Puts every known panel somewhere (its default edge if it is new) and drops unknown ids.
  void reconcile(const std::vector<std::pair<std::string, DockEdge>>& panels);
  void move(const std::string& panel, DockEdge to);
  // The edge holding panel, if any; makes it the active tab there.
  bool show(const std::string& panel);

  nlohmann::json toJson() const;
  static DockLayout fromJson(const nlohmann::json& j);
};

struct Rect {
  float x = 0, y = 0, w = 0, h = 0;
};

// Draws the regions inside `area` and returns the rectangle left for the viewport.
// title(id) gives a tab's label; draw(id) draws the panel body of the active tab.
Rect drawDockLayout(DockLayout& layout, Rect area, const std::function<std::string(const std::string&)>& title,
                    const std::function<void(const std::string&)>& draw);

}  // namespace dismantle::ui
