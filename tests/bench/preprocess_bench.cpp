// Per-stage time, peak memory and output size of preprocessing (issue 3, SPEC §7), for the
// samples, the tests/data models and the synthetic engine. Prints a markdown table for
// tests/bench/RESULTS.md. Each stage cell is "wall / CPU seconds, peak RSS" (CPU = user + system
// of all threads, the honest number on a shared machine). Runs the real pipeline (runPipeline with cpuStages()); stage times come
// from the pipeline's own stage boundaries, peak RSS per stage from /proc (reset between stages).
//
//   preprocess_bench [--samples] [--data] [--engine 128,512,2048] [--triangles-per-part T]
//                    [--segments N] [--stops N] [--lambda N] [--keep DIR] [--cull] [--runs N]
//                    [--whole-obstacles] [--model PATH]...
// --whole-obstacles builds every C-space obstacle whole instead of only where its queries reach
// (BlockingOptions::pruneFromCandidates; the relations are the same, the second table says the cost).
// --runs N prints the median of N pipeline runs per stage (peak RSS: the largest); --model adds any
// loadable model file.
// --cull adds a culling report like the thesis's Table 4.1: Li & McMains candidates and kept
// primitives summed over every ordered pair of shrunk group representatives.
// The engine is tessellated to about T triangles per part (default 1050: 512 parts ≈ 537K
// triangles, the Aviation Engine's scale); --segments N fixes the round-feature tessellation instead.
// With no selection it runs --samples --data.
#include <sys/resource.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/io/load.h"
#include "engine/preprocess/cspace/blocking.h"
#include "engine/preprocess/cspace/cspace_object.h"
#include "engine/preprocess/pipeline.h"
#include "engine/store/static_info_file.h"
#include "samples/builders/samples.h"

using namespace dismantle;
namespace fs = std::filesystem;

namespace {

// Peak resident set size since the last reset, in MiB (Linux: VmHWM, reset via clear_refs).
double peakRssMiB() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}
void resetPeakRss() { std::ofstream("/proc/self/clear_refs") << "5"; }

// User + system CPU time of the whole process (all threads), in seconds.
double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct StageStats {
  double seconds = 0;
  double cpu = 0;
  double peakMiB = 0;
};

// Records when each pipeline stage starts and ends (the pipeline labels every report "k/5 name").
class TimingContext : public TaskContext {
 public:
  void progress(double fraction, std::string_view stage) override {
    std::lock_guard lock(mutex_);
    if (stage != current_) {
      close();
      current_ = std::string(stage);
      resetPeakRss();
      start_ = std::chrono::steady_clock::now();
      cpuStart_ = cpuSeconds();
    }
    if (fraction >= 1.0) close();
  }
  bool cancelled() const override { return false; }
  void warn(std::string message) override {
    std::lock_guard lock(mutex_);
    ++warnings;
    (void)message;
  }
  std::map<std::string, StageStats> stats;  // by stage name without "k/5 "
  int warnings = 0;

 private:
  void close() {
    if (current_.empty()) return;
    StageStats& s = stats[current_.substr(current_.find(' ') + 1)];
    s.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    s.cpu += cpuSeconds() - cpuStart_;
    s.peakMiB = std::max(s.peakMiB, peakRssMiB());
    current_.clear();
  }
  std::mutex mutex_;
  std::string current_;
  std::chrono::steady_clock::time_point start_;
  double cpuStart_ = 0;
};

struct Options {
  bool samples = false, data = false;
  std::vector<int> engineParts;
  int segments = 0;
  double trianglesPerPart = 1050;
  PreprocessParams params;
  std::string keep;
  bool cull = false;
  bool wholeObstacles = false;      // --whole-obstacles: no query regions (the reference)
  int runs = 1;                     // stage times are the median of this many pipeline runs
  std::vector<std::string> models;  // --model PATH: any loadable file, in addition to the sets
};

std::vector<std::string> cullRows;
std::vector<std::string> blockingRows;  // the blocking stage's own split, one row per case

// Table 4.1: candidates (#V_A·#T_B + #V_B·#T_A triangles, #E_A·#E_B quads) and what culling keeps.
void cullReport(const std::string& name, const StaticInfo& info) {
  const std::size_t ng = info.shrunkShapes.size();
  std::vector<cspace::MeshTopology> topo(ng);
  tbb::parallel_for(std::size_t{0}, ng, [&](std::size_t g) { topo[g] = cspace::buildTopology(info.shrunkShapes[g]); });
  std::vector<cspace::CullStats> st(ng * ng);
  std::vector<std::size_t> prims(ng * ng);
  const auto t0 = std::chrono::steady_clock::now();
  tbb::parallel_for(std::size_t{0}, ng * ng, [&](std::size_t k) {
    const cspace::CSpaceObject cs = cspace::CSpaceObject::build(topo[k / ng], topo[k % ng], true, &st[k]);
    prims[k] = cs.primitiveCount();
  });
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  cspace::CullStats sum;
  std::size_t primSum = 0, primMax = 0;
  for (std::size_t k = 0; k < ng * ng; ++k) {
    sum += st[k];
    primSum += prims[k];
    primMax = std::max(primMax, prims[k]);
  }
  std::size_t tris = 0;
  for (const Mesh& m : info.shrunkShapes) tris += m.triangles.size();
  auto pct = [](std::uint64_t kept, std::uint64_t cand) { return cand ? 100.0 * (1.0 - double(kept) / double(cand)) : 0.0; };
  char buf[512];
  std::snprintf(buf, sizeof buf, "| %s | %zu | %zu | %zu | %llu | %llu | %.2f%% | %llu | %llu | %.2f%% | %.2f%% / %.2f%% | %zu (max %zu) | %.2f s |",
                name.c_str(), ng, tris, ng * ng, static_cast<unsigned long long>(sum.candidateTriangles),
                static_cast<unsigned long long>(sum.keptTriangles), pct(sum.keptTriangles, sum.candidateTriangles),
                static_cast<unsigned long long>(sum.candidateQuads), static_cast<unsigned long long>(sum.keptQuads),
                pct(sum.keptQuads, sum.candidateQuads), 100.0 - pct(sum.testedTriangles, sum.candidateTriangles),
                100.0 - pct(sum.testedQuads, sum.candidateQuads), primSum, primMax, secs);
  cullRows.push_back(buf);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Median over runs of each stage's wall and CPU time; the peak is the largest of the runs.
std::map<std::string, StageStats> medianStats(const std::vector<std::map<std::string, StageStats>>& runs) {
  std::map<std::string, StageStats> out;
  for (const auto& [stage, unused] : runs.front()) {
    std::vector<double> wall, cpu;
    StageStats& m = out[stage];
    for (const auto& r : runs) {
      const auto it = r.find(stage);
      if (it == r.end()) continue;
      wall.push_back(it->second.seconds);
      cpu.push_back(it->second.cpu);
      m.peakMiB = std::max(m.peakMiB, it->second.peakMiB);
    }
    m.seconds = median(wall);
    m.cpu = median(cpu);
  }
  return out;
}

void runCase(const std::string& name, const Assembly& as, const Options& opt) {
  PreprocessParams params = opt.params;
  params.backend = "cpu";
  StaticInfo info;
  std::vector<std::map<std::string, StageStats>> runStats;
  std::vector<double> totals, totalCpus;
  for (int run = 0; run < opt.runs; ++run) {
    TimingContext ctx;
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = cpuSeconds();
    cspace::BlockingStats bst;
    PreprocessStages stages = cpuStages();
    stages.blocking = [&](const Assembly& a, StaticInfo& inf, TaskContext& c) {
      cspace::BlockingOptions bopt;
      if (opt.wholeObstacles) bopt.pruneFromCandidates = ~std::uint64_t{0};
      cspace::computeBlocking(a, inf, c, bopt, &bst);
    };
    try {
      info = runPipeline(as, params, ctx, "bench", stages, "cpu");
      if (run == 0) {
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "| %s | %s | %.2f | %.2f | %.2f | %llu | %llu | %llu (%.0f %% reached) | %llu / %llu | %llu / %llu | %llu |",
                      name.c_str(), opt.wholeObstacles ? "whole" : "query regions", bst.prefilterSeconds, bst.buildSeconds,
                      bst.castSeconds, static_cast<unsigned long long>(bst.groupPairsBuilt),
                      static_cast<unsigned long long>(bst.partPairs), static_cast<unsigned long long>(bst.regions),
                      bst.regions ? 100.0 * bst.regionReachedSum / double(bst.regions) : 0.0,
                      static_cast<unsigned long long>(bst.cull.prunedTriangles),
                      static_cast<unsigned long long>(bst.cull.testedTriangles),
                      static_cast<unsigned long long>(bst.cull.prunedQuads),
                      static_cast<unsigned long long>(bst.cull.testedQuads),
                      static_cast<unsigned long long>(bst.primitives));
        blockingRows.push_back(buf);
      }
    } catch (const Error& e) {
      std::printf("| %s | %zu | %zu | %zu | failed: %s |\n", name.c_str(), as.parts.size(), as.groups.size(),
                  as.triangleCount(), e.what());
      std::fflush(stdout);
      return;
    }
    totals.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    totalCpus.push_back(cpuSeconds() - cpu0);
    runStats.push_back(ctx.stats);
  }
  const double total = median(totals);
  const double totalCpu = median(totalCpus);
  const std::map<std::string, StageStats> stats = medianStats(runStats);
  const auto te = std::chrono::steady_clock::now();
  const std::string bytes = encodeStaticInfo(info);
  const double encodeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - te).count();
  StaticInfo noShapes = info;
  for (Mesh& m : noShapes.shrunkShapes) m = Mesh{};
  const std::size_t blockingBytes = encodeStaticInfo(noShapes).size();
  std::size_t relations = 0;
  for (const PartActions& a : info.actions) {
    for (const SingularAction& s : a.singular) relations += s.blockers.size();
    for (const DualAction& d : a.dual) relations += d.primaryBlockers.size() + d.secondaryBlockers.size();
  }
  if (!opt.keep.empty()) writeStaticInfo((fs::path(opt.keep) / (name + ".dsi")).string(), info);
  if (opt.cull) cullReport(name, info);
  auto cell = [&](const char* stage) {
    const auto it = stats.find(stage);
    const StageStats s = it == stats.end() ? StageStats{} : it->second;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f / %.2f s, %.0f MiB", s.seconds, s.cpu, s.peakMiB);
    return std::string(buf);
  };
  std::printf("| %s | %zu | %zu | %zu | %s | %s | %s | %s | %s | %.2f / %.2f s | %.3f MB (%.3f MB blocking, %zu relations) | %.3f s | %zu |\n",
              name.c_str(), as.parts.size(), as.groups.size(), as.triangleCount(), cell("shrinking").c_str(),
              cell("contacts").c_str(), cell("directions").c_str(), cell("blocking").c_str(), cell("unities").c_str(), total, totalCpu,
              bytes.size() / 1e6, blockingBytes / 1e6, relations, encodeSeconds, info.unities.size());
  std::fflush(stdout);
}

std::vector<int> parseList(const char* text) {
  std::vector<int> v;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) v.push_back(std::stoi(item));
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--samples") opt.samples = true;
    else if (a == "--data") opt.data = true;
    else if (a == "--engine") opt.engineParts = parseList(next());
    else if (a == "--segments") opt.segments = std::stoi(next());
    else if (a == "--triangles-per-part") opt.trianglesPerPart = std::stod(next());
    else if (a == "--stops") opt.params.stops = std::stoi(next());
    else if (a == "--lambda") opt.params.lambda = std::stoi(next());
    else if (a == "--keep") opt.keep = next();
    else if (a == "--cull") opt.cull = true;
    else if (a == "--whole-obstacles") opt.wholeObstacles = true;
    else if (a == "--runs") opt.runs = std::max(1, std::stoi(next()));
    else if (a == "--model") opt.models.push_back(next());
    else {
      std::fprintf(stderr, "usage: %s [--samples] [--data] [--engine N,...] [--triangles-per-part T] [--segments N] [--stops N] [--lambda N] [--keep DIR] [--cull] [--runs N] [--whole-obstacles] [--model PATH]...\n", argv[0]);
      return 2;
    }
  }
  if (!opt.samples && !opt.data && opt.engineParts.empty() && opt.models.empty()) opt.samples = opt.data = true;

  std::printf("| model | parts | groups | triangles | shrinking | contacts | directions | blocking | unities | total (wall / CPU) | output | encode | unity pairs |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  if (opt.samples)
    for (const samples::SampleSpec& spec : samples::allSamples()) runCase("sample " + spec.name, samples::buildSample(spec), opt);
  if (opt.data) {
    const fs::path data = fs::path(DISMANTLE_SOURCE_DIR) / "tests/data";
    const char* models[] = {"brep_mal_nut_rod_screw/derived/mal_assembly.obj", "iv_simpleEngine/simpleEngine.iv",
                            "iv_vise/vise.iv", "gltf_2CylinderEngine/2CylinderEngine.gltf",
                            "step_as1-oc-214/derived/as1-oc-214.glb", "obj_asap_beam_assembly/derived/beam_assembly_from_viz_data.glb"};
    for (const char* m : models) {
      try {
        runCase(fs::path(m).filename().string(), loadAssembly((data / m).string()), opt);
      } catch (const Error& e) {
        std::printf("| %s | load failed: %s |\n", m, e.what());
      }
    }
  }
  for (const std::string& m : opt.models) {
    try {
      runCase(fs::path(m).filename().string(), loadAssembly(m), opt);
    } catch (const Error& e) {
      std::printf("| %s | load failed: %s |\n", m.c_str(), e.what());
    }
  }
  for (int parts : opt.engineParts) {
    samples::SyntheticEngineParams p =
        samples::syntheticEngineParamsFor(parts, static_cast<std::size_t>(opt.trianglesPerPart * parts));
    if (opt.segments > 0) p = samples::SyntheticEngineParams{parts, opt.segments, 1};
    Assembly as = buildAssembly(samples::syntheticEngineParts(p), "engine", "memory");
    for (Part& part : as.parts)
      if (part.name.rfind("crankcase", 0) == 0) part.fixed = true;
    runCase("synthetic engine " + std::to_string(parts), as, opt);
  }
  if (opt.cull) {
    std::printf("\n| model | groups | group triangles | group pairs | candidate triangles | kept | Cull_T | candidate quads | kept | Cull_Q | exact rule tests (tri / quad, %% of candidates) | C-space triangles (largest pair) | build time (wall) |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string& r : cullRows) std::printf("%s\n", r.c_str());
  }
  std::printf("\n| model | obstacles | prefilter s | build s | cast s (overlaps build) | group pairs built | part pairs | built from query regions | listed triangle candidates left out / tested | quads left out / tested | C-space primitives kept |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& r : blockingRows) std::printf("%s\n", r.c_str());
  return 0;
}
