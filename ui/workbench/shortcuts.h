#pragma once
// The workbench's keyboard shortcuts, in one table so the menu labels, the Help window, the
// key handler and the script command `key` agree (§4.2.6: rendering styles have hotkeys).
#include <functional>
#include <string>
#include <vector>

namespace dismantle::ui {

class Workbench;

struct Shortcut {
  std::string name;  // "T", "Ctrl+O", "Shift+F", "Escape", "Alt+Up" ...
  int glfwKey;
  bool ctrl, shift;
  std::string description;
  std::function<void(Workbench&)> action;
  bool alt = false;
};

const std::vector<Shortcut>& shortcuts();

}  // namespace dismantle::ui
