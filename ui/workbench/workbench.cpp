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
#include "engine/plan/workspace.h"
#include "engine/preprocess/pipeline.h"
#include "engine/store/content_hash.h"
#include "engine/store/static_info_file.h"
#include "ui/plan/action_arrows.h"
#include "ui/plan/action_text.h"
#include "ui/plan/focus.h"
#include "ui/render/png_writer.h"
#include "ui/workbench/file_dialog.h"
#include "ui/workbench/key_queue.h"
#include "ui/workbench/script.h"
#include "ui/workbench/static_info_cache.h"
#include "ui/workbench/theme.h"
#include "ui/workbench/up_axis.h"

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
  sweepTask_.reset();
  preprocessTask_.reset();
  loadTask_.reset();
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

bool Workbench::busy() const { return (loadTask_ && loadTask_->running()) || preprocessing() || sweeping(); }

bool Workbench::settled() const { return doc_.hasModel() && !busy(); }

void Workbench::setScript(std::unique_ptr<ScriptRunner> script) { script_ = std::move(script); }

bool Workbench::scriptFinished() const { return !script_ || script_->finished(); }

bool Workbench::scriptFailed() const { return script_ && script_->failed(); }

// ---------------------------------------------------------------- commands

void Workbench::openFile(const std::string& path) {
  log(LogEntry::Level::Info, "opening " + path);
  loadFailed_ = false;
  pendingWorkspace_.clear();
  std::string model = path, namedInfo;
  std::optional<PreprocessParams> params;  // a workspace's: they choose the static information
  if (isWorkspacePath(path)) {
    try {
      const Workspace ws = peekWorkspace(path);  // InputError naming the file when it is not one
      if (ws.modelFile.empty()) throw InputError(path, "the workspace names no model file");
      model = ws.modelFile;
      namedInfo = ws.staticInfoFile;
      params = ws.params;
    } catch (const std::exception& e) {
      loadFailed_ = true;
      log(LogEntry::Level::Error, e.what());
      return;
    }
    pendingWorkspace_ = path;
  }
  struct Loaded {
    std::shared_ptr<Assembly> assembly;
    std::string hash, cacheFile, cacheNote;
    std::shared_ptr<StaticInfo> cached;
  };
  auto result = std::make_shared<Loaded>();
  loadTask_ = std::make_unique<BackgroundTask>(
      "Loading " + std::filesystem::path(model).filename().string(), queue_,
      [model, namedInfo, params, result](TaskContext& ctx) {
        ctx.progress(0.0, "loading");
        result->assembly = std::make_shared<Assembly>(loadAssembly(model));
        ctx.progress(0.8, "loading");
        // Static information computed before for this very file loads at once: from the cache
        // (made with the workspace's parameters, else the latest), else from the file a
        // workspace names (when it still matches the model and the parameters).
        result->hash = store::modelContentHash(model);
        std::string key;
        if (params) {
          const PreprocessParams resolved = resolveParams(*result->assembly, *params);
          key = paramsKey(resolved);
          result->cacheFile = staticInfoCachePath(result->hash, resolved);
        } else {
          result->cacheFile = latestStaticInfoCachePath(result->hash);
        }
        result->cached = loadCachedStaticInfo(result->cacheFile, result->hash, *result->assembly, result->cacheNote);
        if (!result->cached && !namedInfo.empty()) {
          result->cached = loadCachedStaticInfo(namedInfo, result->hash, *result->assembly, result->cacheNote);
          if (result->cached && params && paramsKey(result->cached->params) != key) result->cached.reset();
          if (result->cached) result->cacheFile = namedInfo;
        }
        ctx.progress(1.0, "loading");
      },
      [this, model, params, result, direct = model == path](BackgroundTask::Outcome outcome,
                                                           const std::string& message) {
        if (outcome == BackgroundTask::Outcome::Done)
          onModelLoaded(result->assembly, model, result->hash, result->cached, result->cacheFile, params);
        else {
          loadFailed_ = true;
          pendingWorkspace_.clear();
          // The previous document stays as it was. A .json that is no workspace was read as
          // placed OBJ parts: say so, since the user may have meant a workspace.
          const bool json = direct && std::filesystem::path(model).extension() == ".json";
          log(LogEntry::Level::Error,
              message + (json ? " (read as placed OBJ parts: it is not a dismantle workspace)" : ""));
        }
      });
}

void Workbench::runPreprocess() {
  if (!doc_.hasModel()) return;
  if (const std::string problem = doc_.params.validate(); !problem.empty()) {
    log(LogEntry::Level::Error, "preprocessing: " + problem);
    return;
  }
  auto assembly = doc_.assembly;
  const PreprocessParams params = doc_.params;
  const std::string hash = doc_.modelHash;
  auto result = std::make_shared<std::shared_ptr<StaticInfo>>();
  auto seconds = std::make_shared<double>(0.0);
  auto cacheFile = std::make_shared<std::string>();
  log(LogEntry::Level::Info, "preprocessing " + std::filesystem::path(doc_.path).filename().string());
  preprocessTask_ = std::make_unique<BackgroundTask>(
      "Preprocessing", queue_,
      [assembly, params, hash, result, seconds, cacheFile](TaskContext& ctx) {
        const auto t0 = std::chrono::steady_clock::now();
        auto info = std::make_shared<StaticInfo>(preprocess(*assembly, params, ctx, hash));
        *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        try {
          const std::filesystem::path cache = staticInfoCachePath(hash, info->params);  // resolved ones
          std::filesystem::create_directories(cache.parent_path());
          writeStaticInfo(cache.string(), *info);
          *cacheFile = cache.string();
        } catch (const std::exception& e) {
          ctx.warn(std::string("cannot cache static information: ") + e.what());
        }
        *result = std::move(info);
      },
      [this, assembly, result, seconds, cacheFile](BackgroundTask::Outcome outcome, const std::string& message) {
        if (assembly != doc_.assembly) return;  // a different model was opened meanwhile
        if (outcome == BackgroundTask::Outcome::Done)
          onPreprocessed(*result, *seconds, *cacheFile);
        else if (outcome == BackgroundTask::Outcome::Cancelled)
          log(LogEntry::Level::Info, "preprocessing cancelled; the previous results stay in use");
        else
          log(LogEntry::Level::Error, "preprocessing failed: " + message);
      });
}

void Workbench::cancelPreprocess() {
  if (preprocessTask_) preprocessTask_->cancel();
}

void Workbench::onPreprocessed(std::shared_ptr<StaticInfo> info, double seconds, const std::string& cacheFile) {
  doc_.info = std::move(info);
  startPlanner();  // keeps the edits made so far when they fit the new information
  lastPreprocessSeconds_ = seconds;
  staticInfoFile_ = cacheFile;  // empty when it could not be cached (warned)
  sceneDirty_ = true;
  char line[200];
  std::snprintf(line, sizeof line, "preprocessed in %.2f s (%s): %zu contacts, %zu unities", seconds,
                doc_.info->backendUsed.c_str(), doc_.info->contacts.size(), doc_.info->unities.size());
  log(LogEntry::Level::Info, line);
  for (const std::string& w : doc_.info->warnings) log(LogEntry::Level::Warning, w);
  if (preprocessTask_)
    for (const std::string& w : preprocessTask_->progress().warnings())
      if (std::find(doc_.info->warnings.begin(), doc_.info->warnings.end(), w) == doc_.info->warnings.end())
        log(LogEntry::Level::Warning, w);
}

void Workbench::onModelLoaded(std::shared_ptr<Assembly> assembly, const std::string& path, const std::string& hash,
                              std::shared_ptr<StaticInfo> cached, const std::string& cacheFile,
                              const std::optional<PreprocessParams>& params) {
  preprocessTask_.reset();  // it was for the previous model
  sweepTask_.reset();
  doc_.plan.reset();  // before the assembly and information it points into
  doc_ = Document{};
  selectedPartitions_.clear();
  keepFocusValid();  // no planner yet: back to P0
  doc_.path = path;
  doc_.modelHash = hash;
  doc_.assembly = std::move(assembly);
  doc_.required.assign(doc_.assembly->parts.size(), 0);
  if (params) doc_.params = *params;  // the workspace's, whether or not their results are cached
  selection_.clear();
  scene_->setAssembly(doc_.assembly.get());
  camera_ = OrbitCamera{};
  upAxis_ = UpAxis::Auto;  // unless the user chose one for this model before
  if (const auto it = settings_.upAxisByModel.find(hash); it != settings_.upAxisByModel.end())
    parseUpAxis(it->second, upAxis_);
  applyUpAxis();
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
  if (cached) {
    doc_.info = std::move(cached);
    if (!params) doc_.params = doc_.info->params;
    staticInfoFile_ = cacheFile;
    log(LogEntry::Level::Info, "static information loaded from " + cacheFile);
    startPlanner();
  } else if (autoPreprocess_) {
    runPreprocess();
  }
}

void Workbench::closeDocument() {
  preprocessTask_.reset();
  loadTask_.reset();
  sweepTask_.reset();
  doc_.plan.reset();
  doc_ = Document{};
  selection_.clear();
  selectedPartitions_.clear();
  keepFocusValid();
  pendingWorkspace_.clear();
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
  syncPartitionSelection();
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
  syncPartitionSelection();
  sceneDirty_ = true;
}

void Workbench::clearSelection() {
  selection_.clear();
  selectedPartitions_.clear();
  sceneDirty_ = true;
}

void Workbench::setRequired(const std::vector<int>& parts, bool required) {
  if (doc_.plan) {
    // A required part makes its leaf partition required; clearing it clears every partition
    // holding it, so it is no longer red anywhere.
    planEdit(required ? "required" : "not required", [&](Planner& planner) {
      for (int p : parts) {
        if (p < 0 || p >= doc_.partCount()) continue;
        int x = planner.tree().leafOf(p);
        if (required) {
          if (!planner.tree().node(x).required) planner.setRequired(x, true);
          continue;
        }
        for (; x > PartitionTree::kRoot; x = planner.tree().node(x).parent)
          if (planner.tree().node(x).required) planner.setRequired(x, false);
      }
    });
    return;
  }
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
  // In the planner at once (the parameters take effect at the next preprocessing run).
  if (doc_.plan)
    planEdit("fixed", [&](Planner& planner) {
      for (int p : parts)
        if (p >= 0 && p < doc_.partCount() && !doc_.info->fixed[std::size_t(p)]) planner.setPlannerFixed(p, fixed);
    });
  doc_.modified = true;
  sceneDirty_ = true;
}

void Workbench::setSeparator(const std::vector<int>& parts, bool separator) {
  for (int p : parts)
    if (p >= 0 && p < doc_.partCount()) setName(doc_.params.separators, doc_.partName(p), separator);
  if (doc_.plan && separator) {
    // A separator is a fixed part for planning now; its occlusion culling needs preprocessing.
    planEdit("separator", [&](Planner& planner) {
      for (int p : parts)
        if (p >= 0 && p < doc_.partCount() && !doc_.info->fixed[std::size_t(p)]) planner.setPlannerFixed(p, true);
    });
    log(LogEntry::Level::Info, "separators take full effect when preprocessing runs again");
  }
  doc_.modified = true;
  sceneDirty_ = true;
}

void Workbench::setStyle(RenderStyle style) {
  style_ = style;
  sceneDirty_ = true;
}

void Workbench::fitView(bool selectionOnly) {
  if (!doc_.hasModel()) return;
  // The corners of each part's box: tighter than the assembly's box for shapes like the vise,
  // whose box is mostly empty at an angle.
  std::vector<Eigen::Vector3f> points;
  auto addBox = [&](const Aabb& b) {
    if (b.empty()) return;
    for (int k = 0; k < 8; ++k)
      points.emplace_back(float(k & 1 ? b.hi.x() : b.lo.x()), float(k & 2 ? b.hi.y() : b.lo.y()),
                          float(k & 4 ? b.hi.z() : b.lo.z()));
  };
  if (selectionOnly && !selection_.empty())
    for (int p : selection_) addBox(doc_.assembly->partBox(p));
  else if (explosion_ && doc_.plan)
    addBox(doc_.plan->planner().explosion().bounds);  // the exploded parts, all of them
  else if (doc_.plan && focus_ != PartitionTree::kRoot) {
    // The focus partition (§4.2.2), with a margin: the snug fit is tuned for whole assemblies, and
    // the focus is seen inside its context with its arrows.
    Aabb box;
    for (int p : doc_.plan->planner().tree().node(focus_).parts) box.extend(doc_.assembly->partBox(p));
    const Vec3 margin = 0.15 * (box.hi - box.lo);
    if (!box.empty()) addBox(Aabb{box.lo - margin, box.hi + margin});
  } else
    for (int p = 0; p < doc_.partCount(); ++p) addBox(doc_.assembly->partBox(p));
  if (points.empty()) addBox(doc_.assembly->bbox);
  camera_.fit(points, viewportRect_.h > 0 ? viewportRect_.w / viewportRect_.h : 1.6f);
}

void Workbench::applyUpAxis() {
  const UpAxis up = upAxis_ != UpAxis::Auto ? upAxis_ : doc_.hasModel() ? upAxisFor(*doc_.assembly) : UpAxis::Y;
  camera_.zUp = up == UpAxis::Z;
}

void Workbench::setUpAxis(UpAxis up) {
  upAxis_ = up;
  if (doc_.hasModel() && !doc_.modelHash.empty()) {
    if (up == UpAxis::Auto)
      settings_.upAxisByModel.erase(doc_.modelHash);
    else if (settings_.upAxisByModel.size() < 500)
      settings_.upAxisByModel[doc_.modelHash] = upAxisName(up);
  }
  applyUpAxis();
  fitView(false);
  sceneDirty_ = true;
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
  j["ground"] = showGround_;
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
  j["modified"] = doc_.modified;
  j["workspace"] = doc_.workspacePath;
  j["up"] = camera_.zUp ? "z" : "y";
  j["explosion"] = explosion_;
  // Where the required parts are on screen (window pixels), so tests can look for their red.
  if (doc_.hasModel() && viewportRect_.w > 0) {
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    for (int p = 0; p < doc_.partCount(); ++p) {
      if (!doc_.isRequired(p)) continue;
      const Aabb b = doc_.assembly->partBox(p);
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3f corner(float(c & 1 ? b.hi.x() : b.lo.x()), float(c & 2 ? b.hi.y() : b.lo.y()),
                                     float(c & 4 ? b.hi.z() : b.lo.z()));
        Eigen::Vector2f px;
        if (!camera_.project(corner, viewportRect_.w, viewportRect_.h, px)) continue;
        x0 = std::min(x0, px.x()), y0 = std::min(y0, px.y()), x1 = std::max(x1, px.x()), y1 = std::max(y1, px.y());
      }
    }
    if (x1 >= x0)
      j["required_screen_box"] = {viewportRect_.x + x0, viewportRect_.y + y0, viewportRect_.x + x1,
                                  viewportRect_.y + y1};
  }
  if (doc_.plan) {
    PlanSession& s = *doc_.plan;
    const PlanResult& plan = s.plan();
    nlohmann::json pj;
    pj["solved"] = plan.solved;
    pj["phases"] = plan.phases.size();
    pj["steps"] = plan.sequence.size();
    pj["problems"] = nlohmann::json::array();
    for (const Problem& pr : plan.problems)
      pj["problems"].push_back({{"partition", s.label(pr.partition)}, {"reason", pr.reason}});
    pj["sequence"] = nlohmann::json::array();
    for (const SequenceStep& st : plan.sequence) pj["sequence"].push_back(s.label(st.partition));
    nlohmann::json fused = nlohmann::json::array(), designated = nlohmann::json::array();
    for (const PartitionNode& n : s.planner().tree().nodes()) {
      if (!n.alive) continue;
      if (n.id > doc_.partCount()) fused.push_back(s.partNames(n.id, 1000));
      if (n.designated)
        designated.push_back({{"partition", s.label(n.id)}, {"action", actionKeyText(n.designated->key)}});
    }
    pj["fused"] = fused;
    pj["designated"] = designated;
    pj["can_undo"] = s.planner().canUndo();
    pj["focus_sequence"] = nlohmann::json::array();  // the steps inside the focus (Plan panel)
    for (const SequenceStep& st : plan.sequence)
      if (insideFocus(s.planner().tree(), focus_, st.partition)) pj["focus_sequence"].push_back(s.label(st.partition));
    j["plan"] = pj;
  }
  // The focus partition (§4.2.2): its path, its children (the working set) and how each part is
  // drawn — shown (working set), ghost (dimmed context) or hidden — as last given to the renderer.
  j["focus"] = doc_.plan ? doc_.plan->label(focus_) : "P0";
  j["focus_path"] = nlohmann::json::array();
  j["working_set"] = nlohmann::json::array();
  if (doc_.plan) {
    for (int x : focusPath()) j["focus_path"].push_back(doc_.plan->label(x));
    for (int c : doc_.plan->planner().tree().node(focus_).children) j["working_set"].push_back(doc_.plan->label(c));
  }
  j["shown_parts"] =
      names([&](int p) { return p < int(appearance_.size()) && appearance_[p].visible && appearance_[p].pickable; });
  j["ghost_parts"] =
      names([&](int p) { return p < int(appearance_.size()) && appearance_[p].visible && !appearance_[p].pickable; });
  j["hidden_parts"] = names([&](int p) { return p < int(appearance_.size()) && !appearance_[p].visible; });
  j["selected_partitions"] = nlohmann::json::array();
  for (int x : selectedPartitions_)
    j["selected_partitions"].push_back(doc_.plan ? doc_.plan->label(x) : std::to_string(x));
  j["frame"] = frameIndex_;
  return j.dump(2);
}

// ---------------------------------------------------------------- frame

void Workbench::rebuildScene() {
  if (!doc_.hasModel()) return scene_->setGround(GroundPlane{});  // closed: no floor under nothing
  AppearanceInput in;
  in.style = style_;
  in.selection = selection_;
  std::vector<Vec3> offsets;  // explosion preview (§3.4.4.1), per part
  if (doc_.plan) {
    in.involved = doc_.plan->involvedParts();
    if (showProblems_) in.problem = doc_.plan->problemParts();  // the diagnosis, outlined
    if (explosion_) offsets = doc_.plan->planner().explosion().partOffset;
    if (focus_ != PartitionTree::kRoot) {
      in.inFocus = partsInFocus(doc_.plan->planner().tree(), focus_);
      in.focusChild = childIndexInFocus(doc_.plan->planner().tree(), focus_);
    }
  }
  appearance_ = computeAppearance(doc_, in);
  for (std::size_t p = 0; p < offsets.size() && p < appearance_.size(); ++p)
    appearance_[p].displacement = offsets[p].cast<float>();
  scene_->parts()->setAppearance(appearance_);
  placeGround();
  OverlayRenderer& overlay = scene_->overlay();
  overlay.clear();
  if (doc_.plan) addPlanArrows(overlay, *doc_.plan, selectedPartitions_, offsets, focus_);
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

void Workbench::placeGround() {
  if (!showGround_ || !doc_.hasModel()) return scene_->setGround(GroundPlane{});
  // Under the exploded parts too, so the preview never sinks through the floor.
  Aabb box = doc_.assembly->bbox;
  if (explosion_ && doc_.plan) box.extend(doc_.plan->planner().explosion().bounds);
  scene_->setGround(groundUnder(box, camera_.zUp));
}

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
  if (frameIndex_ > 0)
    frameStats_.record(std::chrono::duration<double, std::milli>(t0 - lastFrame_).count(), busy());
  lastFrame_ = t0;
  queue_.drain();
  handleDrops();
  const bool orbiting = orbit_.running();
  if (orbiting) orbit_.turn(camera_);
  beginFrame();
  if (script_ && !script_->finished()) script_->step(*this);
  handleShortcuts();
  if (sceneDirty_) {
    rebuildScene();
    sceneDirty_ = false;
  }
  drawUi();
  drawUnsavedPrompt();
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
