#pragma once
// What the workbench tells the renderer about each part, every time something changes.
#include <Eigen/Core>

namespace dismantle::ui {

struct PartAppearance {
  Eigen::Vector4f colour{0.7f, 0.7f, 0.7f, 1.0f};  // sRGB; alpha < 1 goes to the transparent pass
  Eigen::Vector3f displacement = Eigen::Vector3f::Zero();  // explosion / animation offset
  bool visible = true;
  bool selected = false;  // highlight rim (selection)
  bool problem = false;   // orange rim (diagnosis, §3.4.3)
  bool pickable = true;   // false: context outside the focus partition, clicks go through it
  // Shown through whatever hides it (issue 17): required, selected and diagnosed parts, so a part
  // enclosed by others is still found on screen, in every style.
  bool xray = false;
};

}  // namespace dismantle::ui
