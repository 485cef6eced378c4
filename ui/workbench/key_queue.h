#pragma once
// Key presses as GLFW reports them, queued until the next frame handles shortcuts. ImGui 1.86
// keeps only a key's state at each frame, so a press and release between two frames (a quick tap
// while llvmpipe draws a slow frame, or xdotool's `key`) would never show as pressed; the queue
// sees every press. ImGui's GLFW backend chains to this callback (installed before it).
#include <vector>

struct GLFWwindow;

namespace dismantle::ui {

struct KeyPress {
  int glfwKey = 0;
  bool ctrl = false, shift = false, alt = false;
};

// Call before ImGui_ImplGlfw_InitForOpenGL(window, true), so ImGui keeps receiving the keys.
void installKeyQueue(GLFWwindow* window);
// The presses since the last call (not auto-repeats), oldest first.
std::vector<KeyPress> takeKeyPresses();

}  // namespace dismantle::ui
