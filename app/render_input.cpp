#include "app/render_input.h"

#include <cstdio>
#include <filesystem>

#include "app/cli_task_context.h"
#include "app/load_options_arg.h"
#include "app/static_info_cli.h"
#include "engine/core/error.h"
#include "engine/io/child_reader.h"
#include "engine/io/load.h"
#include "engine/io/model_key.h"
#include "engine/plan/workspace.h"
#include "engine/session/workspace_path.h"
#include "engine/store/preprocess_and_cache.h"
#include "engine/store/static_info_cache.h"
#include "engine/store/static_info_file.h"

namespace dismantle::app {
namespace {

// Cached static information for the model, else a preprocessing run now (cached afterwards).
std::shared_ptr<StaticInfo> staticInfoFor(const Assembly& as, const std::string& model, const std::string& hash,
                                          const std::optional<PreprocessParams>& params, const std::string& namedInfo) {
  FoundStaticInfo found = findStaticInfo(as, hash, params, namedInfo);
  if (found.info) return found.info;
  const PreprocessParams p = params.value_or(PreprocessParams{});
  if (const std::string problem = p.validate(); !problem.empty()) throw InputError(model, problem);
  // The note says why none serves ("no cached static information", "made with other parameters ...").
  std::fprintf(stderr, "dismantle: %s: %s; preprocessing it now\n", model.c_str(), found.note.c_str());
  InterruptGuard interrupts;
  CliTaskContext ctx(false);
  PreprocessedInfo made = preprocessAndCache(as, model, hash, p, ctx);
  ctx.finish();
  if (made.cacheProblem.empty())
    std::fprintf(stderr, "dismantle: cached it as %s\n", made.file.c_str());
  else
    std::fprintf(stderr, "warning: %s\n", made.cacheProblem.c_str());
  return made.info;
}

}  // namespace

RenderInput loadRenderInput(const std::string& file, bool needPlan, const std::vector<std::string>& fixed, double tolerance,
                            bool flatTree, const std::optional<Tessellation>& tessellation) {
  RenderInput in;
  Document& doc = in.doc;
  doc.path = file;
  doc.params.fixed = fixed;
  std::optional<Workspace> ws;
  std::optional<Tessellation> meshing = tessellation;
  if (isWorkspacePath(file)) {
    ws = peekWorkspace(file);  // InputError naming the file when it is not one
    if (ws->modelFile.empty()) throw InputError(file, "the workspace names no model file");
    if (ws->params) doc.params = *ws->params, doc.params.fixed.insert(doc.params.fixed.end(), fixed.begin(), fixed.end());
    doc.path = ws->modelFile;
    if (!meshing) meshing = ws->tessellation;
  } else if (isStaticInfoFile(file)) {
    auto info = std::make_shared<StaticInfo>(readStaticInfo(file));
    doc.assembly = std::make_shared<Assembly>(loadModelFor(*info, file, std::nullopt, meshing));
    doc.modelHash = info->modelHash;
    doc.params = info->params;
    doc.info = std::move(info);
  }
  // A static-information file's model is loaded already (loadModelFor noted the options there).
  const LoadOptions options = loadOptionsFor(doc.info ? std::nullopt : meshing, doc.path);
  doc.tessellation = meshing.value_or(Tessellation{});
  if (!doc.assembly) doc.assembly = std::make_shared<Assembly>(loadAssemblyCrashProof(doc.path, options));
  for (const std::string& n : fixed)
    if (!doc.assembly->findPart(n)) throw InputError(file, "no part named '" + n + "'");
  if (!doc.info && (needPlan || ws)) {
    doc.modelHash = modelHash(doc.path, options);
    // A workspace's parameters choose its information; a plain model takes what was cached last
    // unless parts are fixed for it.
    std::optional<PreprocessParams> params;
    if (!ws && tolerance >= 0) doc.params.tolerance = tolerance;
    if (ws || !fixed.empty() || tolerance >= 0) params = doc.params;
    doc.info = staticInfoFor(*doc.assembly, doc.path, doc.modelHash, params, ws ? ws->staticInfoFile : "");
  }
  doc.required.assign(doc.assembly->parts.size(), 0);
  if (!doc.info) return in;
  doc.plan = std::make_unique<PlanSession>(doc.assembly, doc.info);
  Planner& planner = doc.plan->planner();
  if (ws) {
    const Workspace full = loadWorkspace(file, planner);
    if (!full.modelHash.empty() && full.modelHash != doc.modelHash)
      std::fprintf(stderr, "warning: %s: the model changed since the workspace was saved\n", file.c_str());
    planner.setState(full.state);
    in.viewJson = full.viewJson;
    doc.workspacePath = file;
  }
  if (flatTree) planner.collapseImported();
  // Parts fixed on the command line that preprocessing did not fix (a static-information file, a
  // workspace or cached information made without them) are fixed in the planner, as the workbench
  // does. Asked of the information itself: doc.isFixed already counts doc.params.fixed, which
  // names them whether or not the information was made with them.
  for (const std::string& n : fixed) {
    const int p = *doc.assembly->findPart(n);
    if (!doc.info->fixed[std::size_t(p)]) planner.setPlannerFixed(p, true);
  }
  return in;
}

}  // namespace dismantle::app
