// `dismantle preprocess MODEL -o FILE [options]`: computes the static assembly information
// (SPEC §3) and writes it atomically. Progress goes to stderr; Ctrl-C (SIGINT) cancels at the
// next poll of the running stage and leaves no output file (a previous FILE stays as it was).
#include <cstdio>
#include <filesystem>

#include "app/args.h"
#include "app/cli_task_context.h"
#include "app/load_options_arg.h"
#include "app/static_info_cli.h"
#include "engine/core/error.h"
#include "engine/io/child_reader.h"
#include "engine/io/load.h"
#include "engine/io/model_key.h"
#include "engine/preprocess/backend.h"
#include "engine/preprocess/pipeline.h"
#include "engine/store/preprocess_and_cache.h"

namespace dismantle::app {
namespace {

Vec3 parseDirection(const std::string& text) {
  Vec3 v;
  const char* p = text.c_str();
  for (int a = 0; a < 3; ++a) {
    char* end = nullptr;
    v[a] = std::strtod(p, &end);
    if (end == p || (a < 2 && *end != ',') || (a == 2 && *end != '\0'))
      throw UsageError{"--direction expects X,Y,Z, got '" + text + "'"};
    p = end + 1;
  }
  return v;
}

}  // namespace

int runPreprocess(const std::vector<std::string>& argv) {
  Args args(expandShortOptions(argv),
            withLoadOptions({"output", "tolerance", "sigma", "lambda", "crack-tolerance", "fov", "res", "contact", "stops", "fixed", "separator", "direction", "backend"}),
            {"quiet"});
  if (args.positionals().size() != 1) throw UsageError{"preprocess needs exactly one MODEL"};
  const auto out = args.value("output");
  if (!out) throw UsageError{"preprocess needs -o FILE"};
  const std::string& model = args.positionals()[0];

  PreprocessParams params;
  params.tolerance = args.tolerance("tolerance", params.tolerance);
  params.sigma = args.number("sigma", params.sigma);
  params.lambda = args.integer("lambda", params.lambda);
  params.crackTolerance = args.number("crack-tolerance", params.crackTolerance);
  params.fovDeg = args.number("fov", params.fovDeg);
  params.res = args.integer("res", params.res);
  params.contactD = args.number("contact", params.contactD);
  if (args.value("contact") && params.contactD < 0) throw UsageError{"--contact must not be negative"};
  params.stops = args.integer("stops", params.stops);
  params.fixed = args.values("fixed");
  params.separators = args.values("separator");
  for (const std::string& d : args.values("direction")) params.extraDirections.push_back(parseDirection(d));
  params.backend = args.value("backend").value_or("auto");
  if (std::string problem = params.validate(); !problem.empty()) throw UsageError{problem};
  const std::optional<Tessellation> tessellation = tessellationArg(args);
  chooseBackend(params.backend, {});  // an unavailable --backend fails now, before the model is read

  namespace fs = std::filesystem;
  const fs::path outDir = fs::path(*out).has_parent_path() ? fs::path(*out).parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(outDir, ec)) throw Error(*out + ": the directory " + outDir.string() + " does not exist");

  InterruptGuard interrupts;
  CliTaskContext ctx(args.flag("quiet"));
  try {
    LoadOptions options = loadOptionsFor(tessellation, model);
    OneStage loading(ctx, "loading");
    options.task = &loading;  // a long STEP read shows its progress and stops on Ctrl-C
    const std::string hash = modelHash(model, options);
    const Assembly as = loadAssemblyCrashProof(model, options);
    for (const std::string& w : as.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (!args.flag("quiet"))
      std::fprintf(stderr, "preprocess: %s: %zu parts, %zu groups, %zu triangles\n", model.c_str(), as.parts.size(),
                   as.groups.size(), as.triangleCount());
    ctx.throwIfCancelled();
    const PreprocessedInfo made = preprocessAndCache(as, model, hash, params, ctx, *out);
    const StaticInfo& info = *made.info;
    ctx.finish();
    if (!args.flag("quiet"))
      std::fprintf(stderr, "preprocess: wrote %s (%ju bytes, backend %s, tolerance %g%s)\n", out->c_str(),
                   static_cast<std::uintmax_t>(fs::file_size(*out, ec)), info.backendUsed.c_str(), info.params.tolerance,
                   params.tolerance < 0 ? (" = " + std::to_string(kDefaultToleranceOfL) + " L, the default").c_str() : "");
  } catch (const Cancelled&) {
    ctx.finish();
    std::fprintf(stderr, "dismantle: preprocessing cancelled; %s was not written\n", out->c_str());
    return 130;  // the shell convention for SIGINT
  }
  return 0;
}

}  // namespace dismantle::app
