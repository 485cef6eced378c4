// A window on the user's display: GLFW 3.3 (X11), GL 4.5 core, vsync, 4× MSAA on screen.
#include <glad/gl.h>
// glad first: GLFW must not pull in the system GL header.
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <mutex>
#include <string>

#include "engine/core/error.h"
#include "ui/render/gl_context.h"

namespace dismantle::ui {
namespace {

std::mutex gErrorMutex;
std::string gLastGlfwError;

void onGlfwError(int code, const char* description) {
  std::lock_guard lock(gErrorMutex);
  gLastGlfwError = std::string(description ? description : "unknown") + " (GLFW error " + std::to_string(code) + ")";
}

std::string lastGlfwError() {
  std::lock_guard lock(gErrorMutex);
  return gLastGlfwError.empty() ? "unknown reason" : gLastGlfwError;
}

class GlfwWindowContext final : public GlContext {
 public:
  GlfwWindowContext(int width, int height, const std::string& title) {
    glfwSetErrorCallback(onGlfwError);
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) throw Error("no display: $DISPLAY is not set");
    if (!glfwInit()) throw Error("no display: cannot initialise GLFW: " + lastGlfwError());
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
      const std::string why = lastGlfwError();
      glfwTerminate();
      throw Error("cannot open an OpenGL 4.5 core window: " + why);
    }
    glfwMakeContextCurrent(window_);
    if (!gladLoadGL(glfwGetProcAddress)) {
      glfwDestroyWindow(window_);
      glfwTerminate();
      throw Error("cannot load OpenGL 4.5 entry points");
    }
    glfwSwapInterval(1);
  }
  ~GlfwWindowContext() override {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  Size2 framebufferSize() const override {
    Size2 s;
    glfwGetFramebufferSize(window_, &s.width, &s.height);
    return s;
  }
  void present() override { glfwSwapBuffers(window_); }
  bool headless() const override { return false; }
  GLFWwindow* window() const override { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> createWindowContext(int width, int height, const std::string& title) {
  return std::make_unique<GlfwWindowContext>(width, height, title);
}

}  // namespace dismantle::ui
