#pragma once
// Where GL commands go. Two backends behind one small interface (ARCHITECTURE.md practice 7):
//   GlfwWindowContext  a window on the user's display (GLFW 3.3, GL 4.5 core), swaps to screen
//   EglHeadlessContext EGL surfaceless (Mesa), no display at all; everything renders into FBOs
// Both load the GL entry points with glad; the renderer and the workbench never know which one
// they run on. Creation failures throw dismantle::Error with a message a user can act on.
#include <memory>
#include <string>

struct GLFWwindow;

namespace dismantle::ui {

struct Size2 {
  int width = 0;
  int height = 0;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  // The size of the default framebuffer (window) or of the requested headless frame.
  virtual Size2 framebufferSize() const = 0;
  // Shows the frame (window) or does nothing (headless).
  virtual void present() = 0;
  virtual bool headless() const = 0;
  // The GLFW window for input, or nullptr when headless.
  virtual GLFWwindow* window() const { return nullptr; }
  // Renderer / vendor strings for logs and reports.
  std::string rendererName() const;
};

// Throws dismantle::Error when no EGL device or no GL 4.5 core context is available.
std::unique_ptr<GlContext> createHeadlessContext(int width, int height);

// Throws dismantle::Error when there is no display ($DISPLAY unset, glfwInit fails) or the
// display cannot give a GL 4.5 core context. The message says which.
std::unique_ptr<GlContext> createWindowContext(int width, int height, const std::string& title);

}  // namespace dismantle::ui
