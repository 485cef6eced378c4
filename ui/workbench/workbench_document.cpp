// The workbench's document commands (SPEC §1, issue 5): opening a model or workspace and
// preprocessing it run as background tasks; their results land on the main thread through the
// queue, and a result for a model no longer open is dropped.
#include <filesystem>

#include "engine/core/error.h"
#include "engine/io/child_reader.h"
#include "engine/io/load.h"
#include "engine/io/model_key.h"
#include "engine/plan/workspace.h"
#include "engine/session/workspace_path.h"
#include "engine/store/preprocess_and_cache.h"
#include "engine/store/static_info_cache.h"
#include "ui/plan/focus.h"
#include "ui/workbench/animation_view.h"
#include "ui/workbench/up_axis.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {

void Workbench::openFile(const std::string& path, std::optional<StarterProblem> starter) {
  log(LogEntry::Level::Info, "opening " + path);
  loadFailed_ = false;
  pendingWorkspace_.clear();
  starter_ = std::move(starter);
  LoadRequest request;
  request.path = request.model = path;
  if (starter_) {
    request.params = PreprocessParams{};  // its fixed parts are fixed for preprocessing too
    request.params->fixed = starter_->fixed;
  }
  if (isWorkspacePath(path)) {
    try {
      const Workspace ws = peekWorkspace(path);  // InputError naming the file when it is not one
      if (ws.modelFile.empty()) throw InputError(path, "the workspace names no model file");
      request.model = ws.modelFile;
      request.namedInfo = ws.staticInfoFile;
      request.params = ws.params;  // they choose the static information
      request.tessellation = ws.tessellation.value_or(Tessellation{});
    } catch (const std::exception& e) {
      loadFailed_ = true;
      log(LogEntry::Level::Error, e.what());
      settings_.removeRecent(path);
      saveSettingsQuietly();
      return;
    }
    pendingWorkspace_ = path;
  }
  startLoading(std::move(request));
}

void Workbench::retessellate(const Tessellation& t) {
  if (!doc_.tessellated() || loading() || t == doc_.tessellation) return;
  if (const std::string problem = t.problem(); !problem.empty()) {
    log(LogEntry::Level::Error, problem);
    return;
  }
  char line[160];
  std::snprintf(line, sizeof line, "tessellating %s again at %g of each part's size",
                std::filesystem::path(doc_.path).filename().string().c_str(), t.deflection);
  log(LogEntry::Level::Info, line);
  LoadRequest request;
  request.path = doc_.workspacePath.empty() ? doc_.path : doc_.workspacePath;
  request.model = doc_.path;
  request.params = doc_.params;
  request.tessellation = t;
  request.retessellation = true;
  if (doc_.plan) request.carried = doc_.plan->planner().state();
  startLoading(std::move(request));
}

void Workbench::cancelLoading() {
  if (tasks_.load) tasks_.load->cancel();
}

void Workbench::startLoading(LoadRequest request) {
  struct Loaded {
    std::shared_ptr<Assembly> assembly;
    std::string hash, cacheFile, cacheNote;
    std::shared_ptr<StaticInfo> cached;
  };
  auto result = std::make_shared<Loaded>();
  const std::string model = request.model;
  tasks_.load = std::make_unique<BackgroundTask>(
      "Loading " + std::filesystem::path(model).filename().string(), tasks_.queue,
      [request, result](TaskContext& ctx) {
        LoadOptions options;
        options.tessellation = request.tessellation;
        options.task = &ctx;  // a STEP read reports each shape tessellated and stops on Cancel
        // Coin / Open CASCADE formats are read in a child process first: a crash there is an error
        // message, not the end of the session (engine/io/child_reader.h).
        result->assembly = std::make_shared<Assembly>(loadAssemblyCrashProof(request.model, options));
        ctx.progress(1.0, "looking for static information");
        // Static information computed before for this very file, meshed this way, loads at once.
        result->hash = modelHash(request.model, options);
        FoundStaticInfo found = findStaticInfo(*result->assembly, result->hash, request.params, request.namedInfo);
        result->cached = std::move(found.info);
        result->cacheFile = std::move(found.file);
        if (found.fewerFixed) result->cacheNote = std::move(found.note);
      },
      [this, request, result](BackgroundTask::Outcome outcome, const std::string& message) {
        if (outcome == BackgroundTask::Outcome::Done) {
          onModelLoaded(result->assembly, result->hash, result->cached, result->cacheFile, request);
          if (!result->cacheNote.empty()) log(LogEntry::Level::Info, "static information " + result->cacheNote);
          return;
        }
        loadFailed_ = true;
        pendingWorkspace_.clear();
        if (outcome == BackgroundTask::Outcome::Cancelled) {
          log(LogEntry::Level::Info, "loading " + request.model + " cancelled; " +
                                         (doc_.hasModel() ? "the open document stays as it was" : "nothing is open"));
          return;
        }
        if (outcome == BackgroundTask::Outcome::Failed && !request.retessellation) {
          settings_.removeRecent(request.path);
          saveSettingsQuietly();
        }
        // The previous document stays as it was. A .json that is no workspace was read as
        // placed OBJ parts: say so, since the user may have meant a workspace.
        const bool json = request.model == request.path && std::filesystem::path(request.model).extension() == ".json";
        log(LogEntry::Level::Error, message + (json ? " (read as placed OBJ parts: it is not a dismantle workspace)" : ""));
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
  const std::string model = doc_.path;
  auto result = std::make_shared<PreprocessedInfo>();
  log(LogEntry::Level::Info, "preprocessing " + std::filesystem::path(doc_.path).filename().string());
  tasks_.preprocess = std::make_unique<BackgroundTask>(
      "Preprocessing", tasks_.queue,
      [assembly, model, params, hash, result](TaskContext& ctx) {
        *result = preprocessAndCache(*assembly, model, hash, params, ctx);
        if (!result->cacheProblem.empty()) ctx.warn(result->cacheProblem);
      },
      [this, assembly, result](BackgroundTask::Outcome outcome, const std::string& message) {
        if (assembly != doc_.assembly) return;  // a different model was opened meanwhile
        if (outcome == BackgroundTask::Outcome::Done)
          onPreprocessed(result->info, result->seconds, result->file);
        else if (outcome == BackgroundTask::Outcome::Cancelled)
          log(LogEntry::Level::Info, "preprocessing cancelled; the previous results stay in use");
        else
          log(LogEntry::Level::Error, "preprocessing failed: " + message);
      });
}

void Workbench::cancelPreprocess() {
  if (tasks_.preprocess) tasks_.preprocess->cancel();
}

void Workbench::onPreprocessed(std::shared_ptr<StaticInfo> info, double seconds, const std::string& cacheFile) {
  doc_.info = std::move(info);
  startPlanner();  // keeps the edits made so far when they fit the new information
  lastPreprocessSeconds_ = seconds;
  staticInfoFile_ = cacheFile;  // empty when it could not be cached (warned)
  sceneDirty_ = true;
  char line[200];
  std::snprintf(line, sizeof line, "preprocessed in %.2f s (%s): %zu contacts, %zu inseparable pairs (unities)", seconds,
                doc_.info->backendUsed.c_str(), doc_.info->contacts.size(), doc_.info->unities.size());
  log(LogEntry::Level::Info, line);
  for (const std::string& w : doc_.info->warnings) log(LogEntry::Level::Warning, w);
  if (tasks_.preprocess)
    for (const std::string& w : tasks_.preprocess->progress().warnings())
      if (std::find(doc_.info->warnings.begin(), doc_.info->warnings.end(), w) == doc_.info->warnings.end())
        log(LogEntry::Level::Warning, w);
}

void Workbench::onModelLoaded(std::shared_ptr<Assembly> assembly, const std::string& hash,
                              std::shared_ptr<StaticInfo> cached, const std::string& cacheFile,
                              const LoadRequest& request) {
  const std::string& path = request.model;
  const std::optional<PreprocessParams>& params = request.params;
  const std::string workspacePath = doc_.workspacePath;  // a retessellated document keeps its file
  const std::vector<char> required = doc_.requiredParts();
  tasks_.preprocess.reset();  // it was for the previous model
  tasks_.sweep.reset();
  doc_.plan.reset();  // before the assembly and information it points into
  doc_ = Document{};
  history_.clear();  // a new document (a retessellated one keeps its problem, not its undo steps)
  selectedPartitions_.clear();
  keepFocusValid();  // no planner yet: back to P0
  doc_.path = path;
  doc_.modelHash = hash;
  doc_.tessellation = request.tessellation;
  doc_.assembly = std::move(assembly);
  doc_.required.assign(doc_.assembly->parts.size(), 0);
  if (params) doc_.params = *params;  // the workspace's, whether or not their results are cached
  carriedState_ = request.carried;
  if (request.retessellation) {
    doc_.workspacePath = workspacePath;
    doc_.modified = true;
    history_.forgetSaved();
    if (required.size() == doc_.required.size()) doc_.required = required;
  }
  scene_->setAssembly(doc_.assembly.get());
  if (!request.retessellation) {  // the same model meshed again keeps the view
    selection_.clear();
    hidden_.clear();
    section_ = Section{};
    const bool ortho = camera_.orthographic;  // a preference of the user, not of the model
    camera_ = OrbitCamera{};
    camera_.orthographic = ortho;
    upAxis_ = UpAxis::Auto;  // unless the user chose one for this model before
    if (const auto it = settings_.upAxisByModel.find(contentOfKey(hash)); it != settings_.upAxisByModel.end())
      parseUpAxis(it->second, upAxis_);
    applyUpAxis();
    camera_.sceneRadius = float(std::max(doc_.assembly->diameter, 1e-9) * 0.5);
    fitPending_ = true;
    settings_.addRecent(request.path);
    saveSettingsQuietly();
  }
  sceneDirty_ = true;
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
  tasks_.stopDocumentWork();
  setAnimation(false);
  animation_->reset();
  doc_.plan.reset();
  doc_ = Document{};
  history_.clear();
  selection_.clear();
  hidden_.clear();
  section_ = Section{};
  selectedPartitions_.clear();
  keepFocusValid();
  pendingWorkspace_.clear();
  carriedState_.reset();
  scene_->setAssembly(nullptr);
  sceneDirty_ = true;
}
}  // namespace dismantle::ui
