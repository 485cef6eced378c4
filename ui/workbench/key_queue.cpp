#include "ui/workbench/key_queue.h"

#include <glad/gl.h>
// glad before GLFW
#include <GLFW/glfw3.h>

#include <mutex>

namespace dismantle::ui {
namespace {

// GLFW calls back on the main thread during glfwPollEvents; the mutex only keeps this safe if
// that ever changes. The window's user pointer belongs to ImGui's backend, hence a global.
std::mutex gKeyMutex;
std::vector<KeyPress> gKeys;

void onKey(GLFWwindow*, int key, int /*scancode*/, int action, int mods) {
  if (action != GLFW_PRESS) return;
  std::lock_guard lock(gKeyMutex);
  if (gKeys.size() < 256)  // nobody took them (no frames): do not grow without bound
    gKeys.push_back({key, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_ALT) != 0});
}

}  // namespace

void installKeyQueue(GLFWwindow* window) { glfwSetKeyCallback(window, onKey); }

std::vector<KeyPress> takeKeyPresses() {
  std::lock_guard lock(gKeyMutex);
  std::vector<KeyPress> out;
  out.swap(gKeys);
  return out;
}

}  // namespace dismantle::ui
