// The workbench's document commands (SPEC §1, issue 5): opening a model or workspace and
// preprocessing it run as background tasks; their results land on the main thread through the
// queue, and a result for a model no longer open is dropped.
#include <filesystem>

#include "engine/core/error.h"
#include "engine/io/load.h"
#include "engine/plan/workspace.h"
#include "engine/preprocess/pipeline.h"
#include "engine/store/content_hash.h"
#include "ui/plan/focus.h"
#include "ui/workbench/static_info_cache.h"
#include "ui/workbench/up_axis.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {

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
      settings_.removeRecent(path);
      saveSettingsQuietly();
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
        // Static information computed before for this very file loads at once.
        result->hash = store::modelContentHash(model);
        FoundStaticInfo found = findStaticInfo(*result->assembly, result->hash, params, namedInfo);
        result->cached = std::move(found.info);
        result->cacheFile = std::move(found.file);
        if (found.fewerFixed) result->cacheNote = std::move(found.note);
        ctx.progress(1.0, "loading");
      },
      [this, path, model, params, result, direct = model == path](BackgroundTask::Outcome outcome,
                                                           const std::string& message) {
        if (outcome == BackgroundTask::Outcome::Done) {
          onModelLoaded(result->assembly, model, result->hash, result->cached, result->cacheFile, params);
          if (!result->cacheNote.empty()) log(LogEntry::Level::Info, "static information " + result->cacheNote);
        } else {
          loadFailed_ = true;
          pendingWorkspace_.clear();
          if (outcome == BackgroundTask::Outcome::Failed) {
            settings_.removeRecent(path);
            saveSettingsQuietly();
          }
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
          *cacheFile = cacheStaticInfo(hash, *info);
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
  hidden_.clear();
  section_ = Section{};
  scene_->setAssembly(doc_.assembly.get());
  const bool ortho = camera_.orthographic;  // a preference of the user, not of the model
  camera_ = OrbitCamera{};
  camera_.orthographic = ortho;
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
  setAnimation(false);
  animation_.reset();
  doc_.plan.reset();
  doc_ = Document{};
  selection_.clear();
  hidden_.clear();
  section_ = Section{};
  selectedPartitions_.clear();
  keepFocusValid();
  pendingWorkspace_.clear();
  scene_->setAssembly(nullptr);
  sceneDirty_ = true;
}
}  // namespace dismantle::ui
