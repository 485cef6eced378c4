#pragma once
// The workbench (SPEC §1, §5; thesis §4.2.2): one window with the planning view in the middle and
// docked panels around it. This class holds the state and the commands; drawing of the viewport
// and menus lives in viewport.cpp / menus.cpp, panels in ui/panels/. It runs on a GlContext, so
// the same code drives the window and the headless (EGL) screenshots and scripts.
#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "engine/plan/workspace.h"
#include "engine/session/document.h"
#include "engine/session/edit_history.h"
#include "ui/panels/panel.h"
#include "ui/plan/screen_labels.h"
#include "ui/render/camera.h"
#include "ui/render/gl_context.h"
#include "ui/render/scene_renderer.h"
#include "ui/workbench/appearance.h"
#include "ui/workbench/background_task.h"
#include "ui/workbench/document_tasks.h"
#include "ui/workbench/first_run.h"
#include "ui/workbench/frame_pacer.h"
#include "ui/workbench/frame_stats.h"
#include "ui/workbench/orbit_benchmark.h"
#include "ui/workbench/settings.h"
#include "ui/workbench/unsaved_prompt.h"

namespace dismantle::ui {

class AnimationView;  // animation_view.h: only the files that draw or drive it include it
class FileDialog;
class ScriptRunner;
class ExplosionCache;  // scene_composition.h
struct ExplosionFor;
struct ShownExtent;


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
  // A model, or a workspace (its model, then its edits); in the background; errors go to the log.
  // `starter`: a problem set up once it is planned (the first run, first_run.h).
  void openFile(const std::string& path, std::optional<StarterProblem> starter = std::nullopt);
  // The one-line hint of a starter problem, while nothing was edited since ("" otherwise).
  std::string statusHint() const { return planEdits_ == hintEdits_ ? hint_ : std::string(); }
  // Loads the open STEP / IGES model again meshed with `t` (Preprocessing panel), keeping the
  // parameters and the edits; static information made for `t` is taken from the cache, else
  // preprocessing runs. Marks the document modified. Not undoable, as the other parameters.
  void retessellate(const Tessellation& t);
  void cancelLoading();  // the previous document stays as it was
  bool loading() const { return DocumentTasks::running(tasks_.load); }
  // Preprocessing with the document's parameters, in the background (SPEC §1.3). The previous
  // static information stays in use until the new one is complete; cancel keeps it.
  void runPreprocess();
  void cancelPreprocess();
  void setAutoPreprocess(bool on) { autoPreprocess_ = on; }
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
  bool groundShown() const { return showGround_; }
  void setGround(bool on) { showGround_ = on, sceneDirty_ = true; }  // the grid under the model
  // ---- what the view shows (issue 21; view state, not part of the problem or the workspace) ----
  // Hide parts, show only these, show everything again. Hidden parts are not drawn or picked and
  // leave the selection; planning ignores visibility.
  void hideParts(const std::vector<int>& parts);
  void isolateParts(const std::vector<int>& parts);
  void showAllParts();
  bool partHidden(int part) const;
  int hiddenCount() const;
  // The section plane across the model's box: off, or along an axis at `position` (0..1 of the
  // box), keeping the side above it (flip: below).
  struct Section {
    int axis = -1;  // 0, 1, 2 = x, y, z; −1 off
    double position = 0.5;
    bool flip = false;
  };
  void setSection(const Section& s);
  const Section& section() const { return section_; }
  void setOrthographic(bool on);
  bool orthographic() const { return camera_.orthographic; }
  // Labels over the view (issue 21 point 9): each plan step's partition numbered and named where
  // it is drawn (exploded in the explosion preview), as balloons in an exploded view.
  void setLabels(bool on) { showLabels_ = on, sceneDirty_ = true; }
  bool labelsShown() const { return showLabels_; }
  void requestScreenshot(const std::string& path);
  void requestQuit() { quit_ = true; }  // no questions (scripts)
  void requestQuitChecked();            // asks first when there are unsaved edits

  // ---- planning (SPEC §1.4, §4): each edit replans at once; errors go to the log ----
  PlanSession* planSession() { return doc_.plan.get(); }
  const std::vector<int>& selectedPartitions() const { return selectedPartitions_; }
  int editedPartition() const;  // the one selected partition (what Properties edits), else −1
  void selectPartition(int partition, bool additive);
  void setPartitionRequired(int partition, bool required);
  void designate(int partition, const Designation& d);
  void clearDesignation(int partition);
  bool fusePartitions(const std::vector<int>& partitions);
  // The same, and every repeated copy of them in the same edit (Planner::fuseLike).
  bool fusePartitionsLike(const std::vector<int>& partitions);
  // Issue 12: fuse suggestion i of the current plan (its stuck partition with its set), or every
  // suggestion round by round until the plan is solved or none is left, as one undoable edit. False (and a log line) when there was nothing to fuse.
  bool fuseSuggestion(std::size_t i);
  bool fuseAllSuggestions();
  // Outlines suggestion i's parts in the view instead of the diagnosis (the Plan panel sets the
  // one under the mouse each frame; −1: none). An index the current plan lacks outlines nothing.
  void previewSuggestion(int i);
  int previewedSuggestion() const { return previewedSuggestion_; }
  void collapsePartition(int partition);
  void flattenPartition(int partition);
  // The document's one undo timeline (engine/session/edit_history.h): planner edits,
  // preprocessing parameters, fixed parts and the view's look, in the order they were made.
  void undo();
  void redo();
  bool canUndo() const { return history_.canUndo(); }
  bool canRedo() const { return history_.canRedo(); }
  // The Preprocessing panel's parameters (and script `param`): undoable, the document modified;
  // they take effect at the next preprocessing run. `what` names the parameter (consecutive
  // changes of one are one edit).
  void setPreprocessParams(const PreprocessParams& params, const std::string& what);
  // The view's background gradient (Display panel): undoable, saved with the workspace.
  void setBackground(const Eigen::Vector3f& top, const Eigen::Vector3f& bottom);

  // ---- the focus partition (thesis §4.2.2): its immediate children are the view's working set,
  // the rest of the assembly is context (dimmed or hidden by the rendering style) ----
  int focusPartition() const { return focus_; }
  std::vector<int> focusPath() const;  // P0 ... focus (the breadcrumb)
  // Enters a partition with children; false (and a log line) otherwise. Frames the focus.
  bool setFocus(int partition);
  void focusSelected();  // Enter: the one selected partition
  void focusParent();    // Backspace, Alt+Up
  // The partition a click on `part` selects: the child of the focus holding it; −1 outside it.
  int partitionInFocus(int part) const;
  // "partition, moving with `key`, is not blocked by `blocker`" from now on (§3.4.3).
  void eraseRelation(int partition, const ActionKey& key, int blocker);
  // An extended motion (§3.4.1.3): the exact sweep runs in the background; the edit lands when
  // it is done (one at a time; a new one replaces a running one).
  void setExtendedMotion(int partition, std::vector<Vec3> legs);
  void clearExtendedMotion(int partition);
  bool sweeping() const { return DocumentTasks::running(tasks_.sweep); }
  std::uint64_t planEdits() const { return planEdits_; }  // grows with every change of the problem
  bool explosionShown() const { return explosion_; }
  void setExplosion(bool on);  // and frames what is then shown
  // The explosion preview's static motion blur (thesis §4.2.4.2; frames 0 = sharp); remembered.
  const MotionBlurParams& explosionBlur() const { return settings_.explosionBlur; }
  void setExplosionBlur(const MotionBlurParams& blur) { settings_.explosionBlur = blur.clamped(), sceneDirty_ = true; }
  bool showProblems() const { return showProblems_; }
  void setShowProblems(bool on) { showProblems_ = on, sceneDirty_ = true; }
  // ---- the animation view (thesis §4.2.5): the plan's animation phases, previewed or animated;
  // entering it leaves the explosion preview, leaving it gives the planning view its camera back ----
  bool animationShown() const { return animationOn_; }
  void setAnimation(bool on);  // refused (logged) without a plan with phases
  const AnimationView& animation() const;
  void selectPhase(int phase);  // its preview, framed (§4.2.5.4)
  void nextPreview();           // Space
  void previousPreview();       // Left
  void animatePhase();          // Right: animate the phase shown; while it animates, confirm it
  void holdAnimation(double seconds);  // the current phase's animation held at this time (scripts)
  UpAxis upAxis() const { return upAxis_; }  // as chosen (Auto: from the model)
  void setUpAxis(UpAxis up);

  // ---- workspace (SPEC §1.6) ----
  bool saveWorkspaceAs(const std::string& path);  // atomic; false (and a log entry) on failure
  // File > Export Instructions (issue 13): the problem as it stands goes to DIR/workspace.json and
  // `dismantle instructions` runs on it in the background (a process of its own: it renders with
  // its own headless GL context), writing DIR/index.html and the pictures. Logged when done.
  void exportInstructions(const std::string& dir);
  bool hasUnsavedEdits() const;
  // Runs `proceed` now, or after the user chose Save or Discard in the unsaved-changes prompt.
  void guardUnsaved(const std::string& what, std::function<void()> proceed);
  bool unsavedPromptOpen() const { return unsaved_.open(); }
  void resolveUnsaved(UnsavedChoice choice);
  // Runs a keyboard shortcut by name ("T", "Ctrl+O", "F", "Escape"...); false if unknown.
  bool runShortcut(const std::string& key);
  // Shortcuts run from the keyboard itself (not by runShortcut): how many so far, and whether
  // `key` was among those after the first `count` (the latest 32 are kept).
  std::uint64_t keyboardShortcutCount() const { return keyboardShortcuts_; }
  bool keyboardShortcutSince(const std::string& key, std::uint64_t count) const;
  void showPanel(const std::string& id) { settings_.layout.show(id); }
  // A panel by its id ("preprocess") or its shown title ("Preprocessing"), any case; throws
  // Error naming the panels when there is none (script `panel NAME`).
  std::string panelId(const std::string& name) const;
  void log(LogEntry::Level level, const std::string& text);

  // ---- state panels read ----
  const Document& document() const { return doc_; }
  const std::vector<int>& selection() const { return selection_; }
  RenderStyle style() const { return style_; }
  bool contactGraphShown() const { return showContacts_; }
  bool busy() const { return tasks_.busy(); }  // a background task is running
  bool lastLoadFailed() const { return loadFailed_; }
  const BackgroundTask* loadTask() const { return tasks_.load.get(); }
  const BackgroundTask* preprocessTask() const { return tasks_.preprocess.get(); }
  bool preprocessing() const { return DocumentTasks::running(tasks_.preprocess); }
  // Seconds the last completed preprocessing took, and where its result is cached.
  double lastPreprocessSeconds() const { return lastPreprocessSeconds_; }
  const std::string& staticInfoFile() const { return staticInfoFile_; }
  const std::deque<LogEntry>& logEntries() const { return log_; }
  const Settings& settings() const { return settings_; }
  GlContext& context() { return context_; }
  SceneRenderer& scene() { return *scene_; }
  OrbitCamera& camera() { return camera_; }
  double frameMs() const { return frameMs_; }
  FrameStats& frameStats() { return frameStats_; }
  OrbitBenchmark& orbitBenchmark() { return orbit_; }  // script `orbit N`
  // Model loaded and no task running: what `--screenshot` waits for.
  bool settled() const;
  // What the main loop's frame pacing depends on (frame_pacer.h), as of the frame just drawn.
  PaceState paceState() const;
  // Waits up to `seconds` for a window event (returns at once without a window).
  void waitForEvents(double seconds);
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
  void handleViewClick(int x, int y, int w, int h);  // a click (no drag) in the 3D view
  void applySection();  // section_ as a plane for the renderer
  void setHidden(const std::vector<int>& parts, bool othersHidden);  // hide (false) or isolate (true)
  void drawLabels(const Rect& view);  // labels_ for this frame, over the 3D view
  void handleShortcuts();
  void handleDrops();
  void rebuildScene();
  void placeGround(const ShownExtent& shown);  // the floor, when on, under shown.ground
  ShownExtent shownNow();  // what the view shows now (scene_composition.h), for Fit All
  // How every part looks in the planning view (style, selection, diagnosis, focus), unmoved; in
  // the animation view without the required parts' red, which is the actors' there.
  std::vector<PartAppearance> planningAppearance() const;
  float viewAspect() const;  // of the 3D view (the animation view's strip takes part of the viewport)
  // The view the explosion preview is laid out for: the view preset chosen last, its up axis and
  // the 3D view's aspect (scene_composition.h).
  ExplosionFor explosionFor() const;
  // The animation view, per frame: follow the plan, render the snapshots when stale, run the clock.
  void updateAnimation(double dt);
  void rebuildAnimationScene();
  void applyAnimationPose();  // the actors moved, nothing else changed
  void drawAnimationOverlay(const Rect& view);
  void drawAnimationStrip(const Rect& strip);
  void animationState(nlohmann::json& j) const;
  bool animating() const;  // the phase shown is animating (not its preview)

  // What a load task reads and what the document takes over once it is done.
  struct LoadRequest {
    std::string path;       // what was opened: a workspace or the model
    std::string model;
    std::string namedInfo;  // a workspace's static-information file
    std::optional<PreprocessParams> params;  // a workspace's (or the document's, retessellating)
    Tessellation tessellation;
    bool retessellation = false;          // the same document meshed again: keep view and edits
    std::optional<ProblemState> carried;  // its edits, restored once it is planned
  };
  void startLoading(LoadRequest request);
  void onModelLoaded(std::shared_ptr<Assembly> assembly, const std::string& hash, std::shared_ptr<StaticInfo> cached,
                     const std::string& cacheFile, const LoadRequest& request);
  void onPreprocessed(std::shared_ptr<StaticInfo> info, double seconds, const std::string& cacheFile);
  // Runs one edit on the planner; a refused edit is logged and changes nothing.
  bool planEdit(const std::string& what, const std::function<void(Planner&)>& change);
  // The same, recorded as one edit with changes made just before it (`before`: the facts then).
  bool planEditFrom(DocumentFacts before, const std::string& what, const std::function<void(Planner&)>& change);
  void afterPlanEdit();
  void replan();
  void startPlanner();
  void applyStarter();  // starter_ on the planner just started, as the state at open
  void addSelectedPartition(int partition);
  void keepFocusValid();  // after an edit: the focus, or the deepest survivor of its old path
  // Why the animation view cannot open ("" when it can): no plan, no required part, not solved.
  std::string nothingToAnimate();
  // Why flattening partition x would change nothing ("" when it would change something).
  std::string nothingToFlatten(int x) const;
  void syncPartitionSelection();
  void applyPendingWorkspace();
  std::string viewJson() const;
  // The document's facts as one value (the undo timeline's unit), and restoring them.
  DocumentFacts facts() const;
  void restoreFacts(const DocumentFacts& f);
  void stepHistory(bool forward);  // redo (true) or undo the edit next to the present
  // Records the edit that just ran, from the facts before it.
  void recordEdit(const std::string& what, DocumentFacts before, bool coalesce = false);
  std::string lookJson() const;  // the view's look the workspace keeps (background)
  void applyLookJson(const std::string& text);
  Workspace currentWorkspace() const;  // needs doc_.plan
  void applyViewJson(const std::string& text);
  void applyUpAxis();
  void saveSettingsQuietly();
  double now() const;

  GlContext& context_;
  std::string settingsFile_;
  Settings settings_;
  std::vector<std::unique_ptr<Panel>> panels_;
  std::unique_ptr<SceneRenderer> scene_;
  OrbitCamera camera_;
  Document doc_;
  EditHistory history_;
  std::vector<int> selection_;
  std::vector<char> hidden_;  // per part: hidden by the user (empty: none)
  bool showLabels_ = false;
  std::vector<ScreenLabel> labels_;  // as drawn in the last frame (stateJson reports them)
  Section section_;
  RenderStyle style_ = RenderStyle::Opaque;
  bool showContacts_ = false;
  bool showGround_ = true;
  std::uint64_t keyboardShortcuts_ = 0;
  std::deque<std::pair<std::uint64_t, std::string>> recentKeys_;  // (serial, shortcut name)
  bool sceneDirty_ = true;
  bool fitPending_ = false;
  bool quit_ = false;
  bool loadFailed_ = false;
  std::deque<LogEntry> log_;
  DocumentTasks tasks_;
  bool autoPreprocess_ = true;
  double lastPreprocessSeconds_ = 0;
  std::string staticInfoFile_;
  std::unique_ptr<FileDialog> fileDialog_;
  std::unique_ptr<ScriptRunner> script_;
  std::vector<std::string> screenshotRequests_;
  std::unique_ptr<RenderTarget> headlessFrame_;  // the whole UI when there is no window
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point lastFrame_ = start_;
  double lastInput_ = -1e9;  // now() of the last frame that saw input (frame_pacer.h)
  double frameMs_ = 0;
  FrameStats frameStats_;
  OrbitBenchmark orbit_;
  std::size_t frameIndex_ = 0;
  Rect viewportRect_;
  std::vector<std::string> drawnPanels_, drawingPanels_;
  std::vector<int> selectedPartitions_;
  int focus_ = 0;                           // P0 until the user enters a partition
  std::vector<int> focusTrail_{0};          // the focus path when it was set (to recover after edits)
  std::vector<PartAppearance> appearance_;  // as last given to the renderer (stateJson reports it)
  std::string pendingWorkspace_;  // applied once the opened model has static information
  std::optional<StarterProblem> starter_;  // set up once the opened model is planned
  std::string hint_;
  std::uint64_t hintEdits_ = ~0ull;  // planEdits_ when the hint was given
  std::optional<ProblemState> carriedState_;  // a retessellated document's edits, for startPlanner
  std::string lastPlanLine_;
  std::string lastDissolvedLine_;  // the last "cannot come off as one" logged (issue 21)
  std::uint64_t planEdits_ = 0;
  bool explosion_ = false, showProblems_ = true;
  int previewedSuggestion_ = -1;
  UpAxis upAxis_ = UpAxis::Auto;
  ViewPreset explosionPreset_ = ViewPreset::Iso;  // the last chosen: the explosion is laid out for it
  bool animationOn_ = false;
  std::unique_ptr<AnimationView> animation_;
  std::unique_ptr<ExplosionCache> explosions_;  // the explosion drawn, for Fit All and the floor too
  OrbitCamera planningCamera_;              // given back when the animation view is left
  std::uint64_t animationShown_ = ~0ull;    // animation_.revision() the scene shows
  int shownPhase_ = -1;                     // phase and stage the scene was built for
  bool shownAnimating_ = false;
  Rect animationView_, stripRect_;          // window pixels, as last drawn
  std::vector<Rect> snapshotRects_;
  UnsavedPrompt unsaved_;
};

}  // namespace dismantle::ui
