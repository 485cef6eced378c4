// The workbench's life and its frame (SPEC §5, issue 5): set-up and tear-down, the per-frame
// order (queue, drops, script, shortcuts, scene, UI, present) and the screenshots taken at the
// end of a frame. Commands live in workbench_document/_edit/_view/_plan/_focus/_workspace.cpp.
#include "ui/workbench/workbench.h"

#include <glad/gl.h>
// glad before GLFW
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdio>
#include <mutex>

#include "ui/render/png_writer.h"
#include "ui/workbench/animation_view.h"
#include "ui/workbench/file_dialog.h"
#include "ui/workbench/key_queue.h"
#include "ui/workbench/scene_composition.h"
#include "ui/workbench/script.h"
#include "ui/workbench/theme.h"

namespace dismantle::ui {
namespace {

// GLFW's drop callback has no user data we may use (ImGui's backend owns the window's), so
// dropped paths wait here until the next frame picks them up.
std::mutex gDropMutex;
std::vector<std::string> gDropped;

void onDrop(GLFWwindow*, int count, const char** paths) {
  std::lock_guard lock(gDropMutex);
  for (int i = 0; i < count; ++i) gDropped.emplace_back(paths[i]);
}

// Any input ImGui saw this frame (read after NewFrame): the pointer moved, a button or key is
// down, the wheel turned or characters were typed.
bool anyInput(const ImGuiIO& io) {
  if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0 || io.MouseWheel != 0 || io.MouseWheelH != 0 ||
      !io.InputQueueCharacters.empty())
    return true;
  for (bool down : io.MouseDown)
    if (down) return true;
  for (bool down : io.KeysDown)
    if (down) return true;
  return false;
}

}  // namespace

Workbench::Workbench(GlContext& context, std::string settingsFile)
    : context_(context), settingsFile_(std::move(settingsFile)), animation_(std::make_unique<AnimationView>()),
      explosions_(std::make_unique<ExplosionCache>()) {
  if (!settingsFile_.empty()) settings_ = loadSettings(settingsFile_);
  parseStyle(settings_.style, style_);
  showGround_ = settings_.ground;
  panels_ = makePanels();
  std::vector<std::pair<std::string, DockEdge>> ids;
  for (const auto& p : panels_) ids.emplace_back(p->id(), p->defaultEdge());
  settings_.layout.reconcile(ids);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is ours (settings), not imgui.ini
  applyTheme();
  if (context_.window()) {
    installKeyQueue(context_.window());  // first: ImGui's backend chains to it
    ImGui_ImplGlfw_InitForOpenGL(context_.window(), true);
    io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;  // needs the backend's key map
    glfwSetDropCallback(context_.window(), onDrop);
  } else {
    const Size2 s = context_.framebufferSize();
    io.DisplaySize = ImVec2(float(s.width), float(s.height));
    headlessFrame_ = std::make_unique<RenderTarget>();
  }
  ImGui_ImplOpenGL3_Init("#version 450");
  scene_ = std::make_unique<SceneRenderer>();
  fileDialog_ = std::make_unique<FileDialog>();
  log(LogEntry::Level::Info, "renderer: " + context_.rendererName());
}

Workbench::~Workbench() {
  // Cancel and join before anything the tasks report to goes away. How long that took is said
  // on stderr: closing must stay prompt however far a task got (issue 5).
  const bool wasBusy = busy();
  const auto t0 = std::chrono::steady_clock::now();
  tasks_.stopDocumentWork();
  if (wasBusy)
    std::fprintf(stderr, "dismantle: background work cancelled on close in %.3f s\n",
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  saveSettingsQuietly();
  scene_.reset();
  ImGui_ImplOpenGL3_Shutdown();
  if (context_.window()) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

double Workbench::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Workbench::log(LogEntry::Level level, const std::string& text) {
  log_.push_back({level, text, now()});
  if (log_.size() > 2000) log_.pop_front();
  // Warnings and errors also go to stderr, so scripted and headless runs show them.
  if (level != LogEntry::Level::Info)
    std::fprintf(stderr, "dismantle: %s%s\n", level == LogEntry::Level::Error ? "error: " : "", text.c_str());
}

void Workbench::saveSettingsQuietly() {
  if (settingsFile_.empty()) return;
  settings_.style = styleName(style_);
  settings_.ground = showGround_;
  try {
    saveSettings(settings_, settingsFile_);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dismantle: cannot save settings: %s\n", e.what());
  }
}

bool Workbench::settled() const { return doc_.hasModel() && !busy(); }

PaceState Workbench::paceState() const {
  PaceState s;
  s.window = context_.window() != nullptr;
  s.busy = busy();
  s.moving = animationOn_ || orbit_.running();
  s.scripted = (script_ && !script_->finished() && !script_->waitingOnTasks(*this)) || frameStats_.recording();
  s.sinceInput = now() - lastInput_;
  return s;
}

void Workbench::waitForEvents(double seconds) {
  if (context_.window() && seconds > 0) glfwWaitEventsTimeout(seconds);
}

void Workbench::setScript(std::unique_ptr<ScriptRunner> script) { script_ = std::move(script); }

bool Workbench::scriptFinished() const { return !script_ || script_->finished(); }

bool Workbench::scriptFailed() const { return script_ && script_->failed(); }

// ---------------------------------------------------------------- frame

void Workbench::beginFrame() {
  if (context_.window()) {
    glfwPollEvents();
    if (glfwWindowShouldClose(context_.window())) {
      glfwSetWindowShouldClose(context_.window(), GLFW_FALSE);
      if (script_ && !script_->finished())
        quit_ = true;  // a scripted run is not asked
      else
        requestQuitChecked();
    }
    ImGui_ImplGlfw_NewFrame();
  } else {
    ImGuiIO& io = ImGui::GetIO();
    const Size2 s = context_.framebufferSize();
    io.DisplaySize = ImVec2(float(s.width), float(s.height));
    io.DeltaTime = 1.0f / 60.0f;
  }
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
}

void Workbench::handleDrops() {
  std::vector<std::string> dropped;
  {
    std::lock_guard lock(gDropMutex);
    dropped.swap(gDropped);
  }
  if (!dropped.empty()) openFile(dropped.front());  // one document at a time: the first wins
}

bool Workbench::frame() {
  const auto t0 = std::chrono::steady_clock::now();
  const double dt = frameIndex_ > 0 ? std::chrono::duration<double>(t0 - lastFrame_).count() : 0.0;
  if (frameIndex_ > 0) frameStats_.record(1000.0 * dt, busy());
  lastFrame_ = t0;
  tasks_.queue.drain();
  handleDrops();
  const bool orbiting = orbit_.running();
  if (orbiting) orbit_.turn(camera_);
  beginFrame();
  if (anyInput(ImGui::GetIO())) lastInput_ = now();
  if (script_ && !script_->finished()) script_->step(*this);
  handleShortcuts();
  if (animationOn_) updateAnimation(dt);
  // The explosion drawn is laid out for the view's preset and aspect: a view resized past a
  // whole ratio is drawn with its own (scene_composition.h).
  if (explosion_ && doc_.plan && !explosions_->lastFor(explosionFor())) sceneDirty_ = true;
  if (sceneDirty_) {
    rebuildScene();
    sceneDirty_ = false;
  }
  drawUi();
  if (const auto choice = unsaved_.draw()) resolveUnsaved(*choice);
  ImGui::Render();
  endFrame();
  if (orbiting) glFinish();  // the benchmark counts the drawing, which llvmpipe finishes late
  frameMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (orbiting) orbit_.record(frameMs_, scene_->drawnTriangles(), int(viewportRect_.w), int(viewportRect_.h));
  ++frameIndex_;
  return !quit_;
}

void Workbench::endFrame() {
  const Size2 s = context_.framebufferSize();
  GLuint fbo = 0;
  if (headlessFrame_) {
    headlessFrame_->resize(s.width, s.height, 0);
    fbo = headlessFrame_->resolvedFramebuffer();
  }
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, s.width, s.height);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.08f, 0.085f, 0.095f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  for (const std::string& path : screenshotRequests_) {
    try {
      if (!context_.window())
        glReadBuffer(GL_COLOR_ATTACHMENT0);
      else
        glReadBuffer(GL_BACK);
      writePng(path, readFramebuffer(fbo, s.width, s.height));
      log(LogEntry::Level::Info, "saved screenshot " + path);
    } catch (const std::exception& e) {
      log(LogEntry::Level::Error, e.what());
    }
  }
  screenshotRequests_.clear();
  context_.present();
}

}  // namespace dismantle::ui
