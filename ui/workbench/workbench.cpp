#include "ui/workbench/workbench.h"

#include <glad/gl.h>
// glad before GLFW
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdio>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/io/load.h"
#include "ui/render/png_writer.h"
#include "ui/workbench/file_dialog.h"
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

}  // namespace

Workbench::Workbench(GlContext& context, std::string settingsFile)
    : context_(context), settingsFile_(std::move(settingsFile)) {
  if (!settingsFile_.empty()) settings_ = loadSettings(settingsFile_);
  parseStyle(settings_.style, style_);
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
  loadTask_.reset();  // cancel and join before anything the task reports to goes away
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
  try {
    saveSettings(settings_, settingsFile_);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dismantle: cannot save settings: %s\n", e.what());
  }
}

bool Workbench::busy() const { return loadTask_ && loadTask_->running(); }

bool Workbench::settled() const { return doc_.hasModel() && !busy(); }

void Workbench::setScript(std::unique_ptr<ScriptRunner> script) { script_ = std::move(script); }

bool Workbench::scriptFinished() const { return !script_ || script_->finished(); }

bool Workbench::scriptFailed() const { return script_ && script_->failed(); }

// ---------------------------------------------------------------- commands

void Workbench::openFile(const std::string& path) {
  log(LogEntry::Level::Info, "opening " + path);
  loadFailed_ = false;
  auto result = std::make_shared<std::shared_ptr<Assembly>>();
  loadTask_ = std::make_unique<BackgroundTask>(
      "Loading " + std::filesystem::path(path).filename().string(), queue_,
      [path, result](TaskContext& ctx) {
        ctx.progress(0.0, "loading");
        *result = std::make_shared<Assembly>(loadAssembly(path));
        ctx.progress(1.0, "loading");
      },
      [this, path, result](BackgroundTask::Outcome outcome, const std::string& message) {
        if (outcome == BackgroundTask::Outcome::Done)
          onModelLoaded(*result, path);
        else {
          loadFailed_ = true;
          log(LogEntry::Level::Error, message);  // the previous document stays as it was
        }
      });
}

void Workbench::onModelLoaded(std::shared_ptr<Assembly> assembly, const std::string& path) {
  doc_ = Document{};
  doc_.path = path;
  doc_.assembly = std::move(assembly);
  doc_.required.assign(doc_.assembly->parts.size(), 0);
  selection_.clear();
  scene_->setAssembly(doc_.assembly.get());
  camera_ = OrbitCamera{};
  camera_.sceneRadius = float(std::max(doc_.assembly->diameter, 1e-9) * 0.5);
  fitPending_ = true;
  sceneDirty_ = true;
  settings_.addRecent(path);
  saveSettingsQuietly();
  const Assembly& as = *doc_.assembly;
  char line[256];
  std::snprintf(line, sizeof line, "loaded %s: %zu parts, %zu groups, %zu triangles", path.c_str(), as.parts.size(),
                as.groups.size(), as.triangleCount());
  log(LogEntry::Level::Info, line);
  for (const std::string& w : as.warnings) log(LogEntry::Level::Warning, w);
}

void Workbench::closeDocument() {
  loadTask_.reset();
  doc_ = Document{};
  selection_.clear();
  scene_->setAssembly(nullptr);
  sceneDirty_ = true;
}

void Workbench::selectPart(int part, bool additive) {
  if (!additive) selection_.clear();
  if (part < 0 || part >= doc_.partCount()) {
    sceneDirty_ = true;
    return;
  }
  auto it = std::find(selection_.begin(), selection_.end(), part);
  if (it != selection_.end()) {
    if (additive) selection_.erase(it);  // Ctrl+click on a selected part deselects it
  } else {
    selection_.push_back(part);
  }
  sceneDirty_ = true;
}

void Workbench::selectByName(const std::vector<std::string>& names, bool additive) {
  if (!additive) selection_.clear();
  for (const std::string& n : names) {
    if (!doc_.hasModel()) throw Error("select " + n + ": no model is open");
    const auto p = doc_.assembly->findPart(n);
    if (!p) throw Error("select: no part named '" + n + "' in " + doc_.path);
    if (std::find(selection_.begin(), selection_.end(), *p) == selection_.end()) selection_.push_back(*p);
  }
  sceneDirty_ = true;
}

void Workbench::clearSelection() {
  selection_.clear();
  sceneDirty_ = true;
}

void Workbench::setRequired(const std::vector<int>& parts, bool required) {
  for (int p : parts)
    if (p >= 0 && p < doc_.partCount()) doc_.required[std::size_t(p)] = required;
  doc_.modified = true;
  sceneDirty_ = true;
}

namespace {
void setName(std::vector<std::string>& names, const std::string& name, bool on) {
  auto it = std::find(names.begin(), names.end(), name);
  if (on && it == names.end()) names.push_back(name);
  if (!on && it != names.end()) names.erase(it);
}
}  // namespace

void Workbench::setFixed(const std::vector<int>& parts, bool fixed) {
  for (int p : parts) {
    if (p < 0 || p >= doc_.partCount()) continue;
    setName(doc_.params.fixed, doc_.partName(p), fixed);
    if (!fixed) setName(doc_.params.separators, doc_.partName(p), false);  // a separator is fixed
  }
  doc_.modified = true;
  sceneDirty_ = true;
}

void Workbench::setSeparator(const std::vector<int>& parts, bool separator) {
  for (int p : parts)
    if (p >= 0 && p < doc_.partCount()) setName(doc_.params.separators, doc_.partName(p), separator);
  doc_.modified = true;
  sceneDirty_ = true;
}

void Workbench::setStyle(RenderStyle style) {
  style_ = style;
  sceneDirty_ = true;
}

void Workbench::fitView(bool selectionOnly) {
  if (!doc_.hasModel()) return;
  Aabb box;
  if (selectionOnly && !selection_.empty())
    for (int p : selection_) box.extend(doc_.assembly->partBox(p));
  else
    box = doc_.assembly->bbox;
  camera_.fit(box, viewportRect_.h > 0 ? viewportRect_.w / viewportRect_.h : 1.6f);
}

void Workbench::setViewPreset(ViewPreset preset) {
  camera_.setPreset(preset);
  fitView(false);
}

void Workbench::requestScreenshot(const std::string& path) { screenshotRequests_.push_back(path); }

std::string Workbench::stateJson() const {
  nlohmann::json j;
  j["panels"] = drawnPanels_;
  j["document"] = doc_.path;
  j["parts"] = doc_.partCount();
  j["style"] = styleName(style_);
  j["busy"] = busy();
  j["preprocessed"] = doc_.info != nullptr;
  auto names = [&](auto pred) {
    nlohmann::json a = nlohmann::json::array();
    for (int p = 0; p < doc_.partCount(); ++p)
      if (pred(p)) a.push_back(doc_.partName(p));
    return a;
  };
  j["required"] = names([&](int p) { return doc_.isRequired(p); });
  j["fixed"] = names([&](int p) { return doc_.isFixed(p); });
  j["selection"] = nlohmann::json::array();
  for (int p : selection_) j["selection"].push_back(doc_.partName(p));
  j["viewport"] = {viewportRect_.x, viewportRect_.y, viewportRect_.w, viewportRect_.h};
  j["frame"] = frameIndex_;
  return j.dump(2);
}

// ---------------------------------------------------------------- frame

void Workbench::rebuildScene() {
  if (!doc_.hasModel()) return;
  AppearanceInput in;
  in.style = style_;
  in.selection = selection_;
  scene_->parts()->setAppearance(computeAppearance(doc_, in));
  OverlayRenderer& overlay = scene_->overlay();
  overlay.clear();
  if (showContacts_ && doc_.info) {
    // Contact graph (§3.3.2): a tube between the box centres of touching parts.
    const Assembly& as = *doc_.assembly;
    const float r = float(as.diameter) * 0.0025f;
    auto centre = [&](int p) {
      const Vec3 c = as.partBox(p).center();
      return Eigen::Vector3f(float(c.x()), float(c.y()), float(c.z()));
    };
    for (const auto& [a, b] : doc_.info->contacts) overlay.addTube(centre(a), centre(b), r, {0.95f, 0.75f, 0.20f, 1});
    for (int p = 0; p < doc_.partCount(); ++p) overlay.addSphere(centre(p), r * 2.2f, {0.95f, 0.85f, 0.45f, 1});
  }
}

void Workbench::beginFrame() {
  if (context_.window()) {
    glfwPollEvents();
    if (glfwWindowShouldClose(context_.window())) quit_ = true;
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
  queue_.drain();
  handleDrops();
  beginFrame();
  if (script_ && !script_->finished()) script_->step(*this);
  handleShortcuts();
  if (sceneDirty_) {
    rebuildScene();
    sceneDirty_ = false;
  }
  drawUi();
  ImGui::Render();
  endFrame();
  frameMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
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
      if (!context_.window()) glReadBuffer(GL_COLOR_ATTACHMENT0);
      else glReadBuffer(GL_BACK);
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
