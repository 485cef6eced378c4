// `dismantle preprocess MODEL -o FILE [options]`: computes the static assembly information
// (SPEC §3) and writes it atomically. Progress goes to stderr; Ctrl-C (SIGINT) cancels at the
// next poll of the running stage and leaves no output file (a previous FILE stays as it was).
#include <csignal>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <unistd.h>

#include "app/args.h"
#include "app/static_info_cli.h"
#include "engine/core/error.h"
#include "engine/io/load.h"
#include "engine/preprocess/backend.h"
#include "engine/preprocess/pipeline.h"
#include "engine/store/content_hash.h"
#include "engine/store/static_info_file.h"

namespace dismantle::app {
namespace {

volatile std::sig_atomic_t gInterrupted = 0;

extern "C" void onInterrupt(int) { gInterrupted = 1; }

// SIGINT sets a flag the stages poll; the handler is one-shot, so a second Ctrl-C kills at once.
struct InterruptGuard {
  struct sigaction previous {};
  InterruptGuard() {
    gInterrupted = 0;
    struct sigaction sa {};
    sa.sa_handler = onInterrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, &previous);
  }
  ~InterruptGuard() { sigaction(SIGINT, &previous, nullptr); }
};

// Progress on stderr: one line per stage with its time; a live percentage on a terminal.
class CliTaskContext : public TaskContext {
 public:
  explicit CliTaskContext(bool quiet) : quiet_(quiet), tty_(::isatty(STDERR_FILENO) != 0) {}
  void progress(double fraction, std::string_view stage) override {
    std::lock_guard lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    if (stage != stage_) {
      finishLine(now);
      stage_ = std::string(stage);
      start_ = now;
      percent_ = -1;
    }
    const int percent = static_cast<int>(100 * std::clamp(fraction, 0.0, 1.0));
    if (!quiet_ && tty_ && percent != percent_) {
      std::fprintf(stderr, "\rpreprocess: %-16s %3d%%", stage_.c_str(), percent);
      std::fflush(stderr);
    }
    percent_ = percent;
  }
  bool cancelled() const override { return gInterrupted != 0; }
  void warn(std::string message) override {
    std::lock_guard lock(mutex_);
    if (tty_ && !stage_.empty() && !quiet_) std::fprintf(stderr, "\n");
    std::fprintf(stderr, "warning: %s\n", message.c_str());
  }
  void finish() {
    std::lock_guard lock(mutex_);
    finishLine(std::chrono::steady_clock::now());
  }

 private:
  void finishLine(std::chrono::steady_clock::time_point now) {
    if (stage_.empty() || quiet_) return;
    const double s = std::chrono::duration<double>(now - start_).count();
    std::fprintf(stderr, "%spreprocess: %-16s done in %.3f s\n", tty_ ? "\r" : "", stage_.c_str(), s);
    stage_.clear();
  }
  bool quiet_, tty_;
  std::mutex mutex_;
  std::string stage_;
  int percent_ = -1;
  std::chrono::steady_clock::time_point start_;
};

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
            {"output", "sigma", "lambda", "crack-tolerance", "fov", "res", "contact", "stops", "fixed", "separator", "direction", "backend"},
            {"quiet"});
  if (args.positionals().size() != 1) throw UsageError{"preprocess needs exactly one MODEL"};
  const auto out = args.value("output");
  if (!out) throw UsageError{"preprocess needs -o FILE"};
  const std::string& model = args.positionals()[0];

  PreprocessParams params;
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
  chooseBackend(params.backend, {});  // an unavailable --backend fails now, before the model is read

  namespace fs = std::filesystem;
  const fs::path outDir = fs::path(*out).has_parent_path() ? fs::path(*out).parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(outDir, ec)) throw Error(*out + ": the directory " + outDir.string() + " does not exist");

  InterruptGuard interrupts;
  CliTaskContext ctx(args.flag("quiet"));
  try {
    const std::string hash = store::modelContentHash(model);
    const Assembly as = loadAssembly(model);
    for (const std::string& w : as.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (!args.flag("quiet"))
      std::fprintf(stderr, "preprocess: %s: %zu parts, %zu groups, %zu triangles\n", model.c_str(), as.parts.size(),
                   as.groups.size(), as.triangleCount());
    ctx.throwIfCancelled();
    StaticInfo info = preprocess(as, params, ctx, hash);
    ctx.finish();
    info.modelFile = fs::absolute(model).lexically_normal().string();  // export/plan reload it from here
    ctx.throwIfCancelled();
    writeStaticInfo(*out, info);
    if (!args.flag("quiet"))
      std::fprintf(stderr, "preprocess: wrote %s (%ju bytes, backend %s)\n", out->c_str(),
                   static_cast<std::uintmax_t>(fs::file_size(*out, ec)), info.backendUsed.c_str());
  } catch (const Cancelled&) {
    ctx.finish();
    std::fprintf(stderr, "dismantle: preprocessing cancelled; %s was not written\n", out->c_str());
    return 130;  // the shell convention for SIGINT
  }
  return 0;
}

}  // namespace dismantle::app
