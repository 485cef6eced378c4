#pragma once
// The workbench (SPEC §1, §5; thesis §4.2.2): one window with the planning view in the middle and
// docked panels around it. This class holds the state and the commands; drawing of the viewport
// and menus lives in viewport.cpp / menus.cpp, panels in ui/panels/. It runs on a GlContext, so
// the same code drives the window and the headless (EGL) screenshots and scripts.
#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ui/panels/panel.h"
#include "ui/render/camera.h"
#include "ui/render/gl_context.h"
#include "ui/render/scene_renderer.h"
#include "ui/workbench/appearance.h"
#include "ui/workbench/background_task.h"
#include "ui/workbench/document.h"
#include "ui/workbench/settings.h"

namespace dismantle::ui {

class FileDialog;
class ScriptRunner;

struct LogEntry {
  enum class Level { Info, Warning, Error } level = Level::Info;
  std::string text;
  double time = 0;  // seconds since start
};

class Workbench {
 public:
  // `settingsFile` empty: do not read or write settings (tests, headless renders).
  Workbench(GlContext& context, std::string settingsFile);
  ~Workbench();

  // One frame: input, background results, UI, 3D view, present. False once the user quit.
  bool frame();
  bool quitRequested() const { return quit_; }

  // ---- commands (menus, shortcuts, panels and scripts all go through these) ----
  void openFile(const std::string& path);  // in the background; errors go to the log
  void closeDocument();
  void selectPart(int part, bool additive);
  void selectByName(const std::vector<std::string>& names, bool additive);
  void clearSelection();
  void setRequired(const std::vector<int>& parts, bool required);
  void setFixed(const std::vector<int>& parts, bool fixed);
  void setSeparator(const std::vector<int>& parts, bool separator);
  void setStyle(RenderStyle style);
  void fitView(bool selectionOnly);
  void setViewPreset(ViewPreset preset);
  void toggleContactGraph() { showContacts_ = !showContacts_, sceneDirty_ = true; }
  void requestScreenshot(const std::string& path);
  void requestQuit() { quit_ = true; }
  // Runs a keyboard shortcut by name ("T", "Ctrl+O", "F", "Escape"...); false if unknown.
  bool runShortcut(const std::string& key);
  void showPanel(const std::string& id) { settings_.layout.show(id); }
  void log(LogEntry::Level level, const std::string& text);

  // ---- state panels read ----
  const Document& document() const { return doc_; }
  Document& mutableDocument() { return doc_; }
  const std::vector<int>& selection() const { return selection_; }
  RenderStyle style() const { return style_; }
  bool contactGraphShown() const { return showContacts_; }
  bool busy() const;  // a background task is running
  bool lastLoadFailed() const { return loadFailed_; }
  const BackgroundTask* loadTask() const { return loadTask_.get(); }
  const std::deque<LogEntry>& logEntries() const { return log_; }
  const Settings& settings() const { return settings_; }
  GlContext& context() { return context_; }
  SceneRenderer& scene() { return *scene_; }
  OrbitCamera& camera() { return camera_; }
  double frameMs() const { return frameMs_; }
  // Model loaded and no task running: what `--screenshot` waits for.
  bool settled() const;
  void setScript(std::unique_ptr<ScriptRunner> script);
  bool scriptFinished() const;
  bool scriptFailed() const;
  void markSceneDirty() { sceneDirty_ = true; }
  FileDialog& fileDialog() { return *fileDialog_; }
  std::size_t frameIndex() const { return frameIndex_; }
  // Panels whose body was drawn in the last frame (the active tab of each shown region).
  const std::vector<std::string>& drawnPanels() const { return drawnPanels_; }
  // A JSON snapshot of what the user sees (panels, selection, flags, style): for scripts/tests.
  std::string stateJson() const;

 private:
  friend struct WorkbenchDrawing;
  void beginFrame();
  void endFrame();
  void drawUi();
  void drawMenuBar();
  void drawStatusBar(float y, float height);
  void drawViewport(const Rect& r);
  void handleShortcuts();
  void handleDrops();
  void rebuildScene();
  void onModelLoaded(std::shared_ptr<Assembly> assembly, const std::string& path);
  void saveSettingsQuietly();
  double now() const;

  GlContext& context_;
  std::string settingsFile_;
  Settings settings_;
  std::vector<std::unique_ptr<Panel>> panels_;
  std::unique_ptr<SceneRenderer> scene_;
  OrbitCamera camera_;
  Document doc_;
  std::vector<int> selection_;
  RenderStyle style_ = RenderStyle::Opaque;
  bool showContacts_ = false;
  bool sceneDirty_ = true;
  bool fitPending_ = false;
  bool quit_ = false;
  bool loadFailed_ = false;
  std::deque<LogEntry> log_;
  MainThreadQueue queue_;  // declared before the tasks: tasks post into it until joined
  std::unique_ptr<BackgroundTask> loadTask_;
  std::unique_ptr<FileDialog> fileDialog_;
  std::unique_ptr<ScriptRunner> script_;
  std::vector<std::string> screenshotRequests_;
  std::unique_ptr<RenderTarget> headlessFrame_;  // the whole UI when there is no window
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point lastFrame_ = start_;
  double frameMs_ = 0;
  std::size_t frameIndex_ = 0;
  Rect viewportRect_;
  std::vector<std::string> drawnPanels_, drawingPanels_;
};

}  // namespace dismantle::ui
