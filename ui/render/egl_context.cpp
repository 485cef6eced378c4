// Headless GL through EGL: Mesa's surfaceless platform (TOOLCHAIN.md) or an NVIDIA EGL device.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <glad/gl.h>

#include <string>

#include "engine/core/error.h"
#include "ui/render/gl_context.h"

namespace dismantle::ui {
namespace {

class EglHeadlessContext final : public GlContext {
 public:
  EglHeadlessContext(int width, int height) : size_{width, height} {
    openDisplay();
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API) failed");
    const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                                    EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    eglChooseConfig(display_, configAttribs, &config, 1, &count);
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_NONE};
    // Surfaceless contexts may be created without a config (EGL_KHR_no_config_context).
    context_ = eglCreateContext(display_, count > 0 ? config : EGLConfig{}, EGL_NO_CONTEXT, contextAttribs);
    if (context_ == EGL_NO_CONTEXT) fail("no OpenGL 4.5 core context");
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) fail("eglMakeCurrent failed");
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress))) fail("cannot load GL 4.5 entry points");
  }
  ~EglHeadlessContext() override { release(); }

  Size2 framebufferSize() const override { return size_; }
  void present() override { glFinish(); }
  bool headless() const override { return true; }

 private:
  // Mesa offers the surfaceless platform; NVIDIA's driver offers its GPUs as EGL devices
  // (EGL_EXT_platform_device), which is how a headless machine with a real GPU renders. The
  // first display that initializes wins; the default display is the last resort.
  void openDisplay() {
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (getPlatformDisplay && tryInitialize(getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                                               nullptr)))
      return;
    if (getPlatformDisplay && queryDevices) {
      EGLDeviceEXT devices[8];
      EGLint count = 0;
      if (queryDevices(8, devices, &count))
        for (EGLint i = 0; i < count; ++i)
          if (tryInitialize(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr))) return;
    }
    if (tryInitialize(eglGetDisplay(EGL_DEFAULT_DISPLAY))) return;
    throw Error("headless rendering: no EGL display could be initialized (is Mesa's or NVIDIA's libEGL installed?)");
  }
  bool tryInitialize(EGLDisplay display) {
    if (display == EGL_NO_DISPLAY) return false;
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) return false;
    display_ = display;
    return true;
  }
  [[noreturn]] void fail(const std::string& what) {
    const EGLint code = eglGetError();
    release();
    throw Error("headless rendering: " + what + " (EGL error 0x" + hex(code) + ")");
  }
  static std::string hex(EGLint v) {
    static const char* digits = "0123456789abcdef";
    std::string s;
    for (int shift = 12; shift >= 0; shift -= 4) s += digits[(v >> shift) & 0xf];
    return s;
  }
  void release() noexcept {
    if (display_ == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    eglTerminate(display_);
    context_ = EGL_NO_CONTEXT;
    display_ = EGL_NO_DISPLAY;
  }

  Size2 size_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::string GlContext::rendererName() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + " / GL " + (version ? version : "?");
}

std::unique_ptr<GlContext> createHeadlessContext(int width, int height) {
  return std::make_unique<EglHeadlessContext>(width, height);
}

}  // namespace dismantle::ui
