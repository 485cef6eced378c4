// Blocking stage, CPU reference vs CUDA backend, on the synthetic engine (samples/builders) at
// several sizes: median wall time of several runs each, and whether the relations are identical.
// Prints a Markdown table (tests/bench/RESULTS.md). Shrinking is off (σ = 0) so that only the
// blocking stage is measured; the other stages are the CPU reference in both backends.
//
//   gpu_blocking_bench [--parts 128,512,2048] [--triangles-per-part 1000] [--runs 3]
//                      [--cpu-max-parts 512] [--res 5] [--stops 255] [--model PATH]... [--model-cpu 0|1]
//                      [--edge-buckets 0|1]
// --model adds a row per assembly file (../shared/data's real CAD exports) prepared with the default
// parameters (σ, tolerance and contacts as `dismantle preprocess` runs them), so the row is the
// blocking stage a user waits for; its "parts" column is the file's name. --model-cpu 0 leaves
// out their CPU reference runs. --edge-buckets 1: the device build's edge scan through the
// Gauss-map lists (DeviceObstacleBuilder::setBucketedEdges).
// Both backends run the one orchestration (engine/preprocess/cspace/blocking.h); a comment line
// per size says where the CPU run's time goes (prefilter / C-space build / ray casting).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "engine/io/load.h"
#include "engine/preprocess/pipeline.h"
#include "engine/preprocess/stages.h"
#include "engine/preprocess/cspace/blocking.h"
#include "gpu/cuda_ray_caster.h"
#include "gpu/device_query.h"
#include "samples/builders/samples.h"

using namespace dismantle;

namespace {

using Clock = std::chrono::steady_clock;

std::vector<int> parseList(const std::string& s) {
  std::vector<int> v;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) v.push_back(std::stoi(item));
  return v;
}

std::string cpuName() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// StaticInfo ready for the blocking stage: identity shrinking (the synthetic rows, σ = 0) or the
// real shrinking and contacts (model rows), the real directions stage.
StaticInfo prepared(const Assembly& as, const PreprocessParams& params, bool realShrink) {
  PreprocessStages s = cpuStages();
  if (!realShrink) {
    s.shrink = [](const Assembly& a, const PreprocessParams&, TaskContext&) {
      std::vector<Mesh> shapes;
      for (const PartGroup& g : a.groups) shapes.push_back(g.shape);
      return shapes;
    };
    s.contacts = [](const Assembly&, double, TaskContext&) { return std::vector<std::pair<int, int>>{}; };
  }
  s.blocking = [](const Assembly&, StaticInfo&, TaskContext&) {};
  s.unities = [](const StaticInfo&) { return std::vector<std::pair<int, int>>{}; };
  NullTaskContext ctx;
  return runPipeline(as, params, ctx, "bench", s, "bench");
}

std::size_t relationCount(const StaticInfo& info) {
  std::size_t n = 0;
  for (const PartActions& a : info.actions) {
    for (const SingularAction& s : a.singular) n += s.blockers.size();
    for (const DualAction& d : a.dual) n += d.primaryBlockers.size() + d.secondaryBlockers.size();
  }
  return n;
}

}  // namespace

// One row: the blocking stage of `as` on the CPU reference (unless !runCpu) and on the device,
// median of `runs`; false when both ran and their relations differ.
bool runCase(const std::string& label, const Assembly& as, const StaticInfo& base, int runs, bool runCpu,
             bool haveGpu, bool bucketedEdges) {
  std::vector<double> cpuT, gpuT;
  StaticInfo cpuInfo, gpuInfo;
  cspace::BlockingStats st{}, cs{};
  gpu::CudaRayCaster::Timing ct{};
  gpu::DeviceObstacleBuilder::Timing split{};
  NullTaskContext ctx;
  if (runCpu)
    for (int r = 0; r < runs; ++r) {
      cpuInfo = base;
      const auto t0 = Clock::now();
      cspace::computeBlocking(as, cpuInfo, ctx, cspace::BlockingOptions{}, &cs);
      cpuT.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    }
  if (!cpuT.empty())
    std::printf("<!-- %s, CPU caster, last run: total %.2f s = prefilter %.2f + C-space build %.2f + "
                "casting %.2f (overlapping the next build); %llu pairs, %llu group pairs -->\n",
                label.c_str(), cs.totalSeconds, cs.prefilterSeconds, cs.buildSeconds, cs.castSeconds,
                static_cast<unsigned long long>(cs.partPairs), static_cast<unsigned long long>(cs.groupPairsBuilt));
  if (haveGpu) {
    gpu::CudaRayCaster caster;  // context creation stays out of the timed runs
    caster.setBucketedEdges(bucketedEdges);
    for (int r = 0; r < runs; ++r) {
      gpuInfo = base;
      caster.resetTiming();
      const auto t0 = Clock::now();
      cspace::computeBlocking(as, gpuInfo, ctx, cspace::BlockingOptions{}, caster, &st);
      gpuT.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
      ct = caster.timing();
      split = caster.buildSplit();
    }
  }
  char cpuCol[32] = "—", gpuCol[200] = "—", speed[32] = "—", same[16] = "—";
  if (!cpuT.empty()) std::snprintf(cpuCol, sizeof cpuCol, "%.2f", median(cpuT));
  if (!gpuT.empty())
    std::snprintf(gpuCol, sizeof gpuCol, "%.2f (%.2f / %.2f / %.2f / %.2f / %.2f + %.2f)", median(gpuT),
                  st.prefilterSeconds, st.buildSeconds, ct.buildSeconds,
                  ct.bvhSeconds + ct.uploadSeconds + ct.downloadSeconds, ct.kernelSeconds, ct.exactSeconds);
  if (!cpuT.empty() && !gpuT.empty()) {
    std::snprintf(speed, sizeof speed, "%.1f×", median(cpuT) / median(gpuT));
    std::snprintf(same, sizeof same, "%s", sameRelations(cpuInfo.actions, gpuInfo.actions) ? "yes" : "NO");
  }
  const cspace::BlockingStats& counts = gpuT.empty() ? cs : st;  // the same counts on either backend
  std::printf("| %s | %zu | %zu | %llu | %llu | %llu | %llu | %s | %s | %s | %s |\n", label.c_str(), as.triangleCount(),
              as.groups.size(), static_cast<unsigned long long>(counts.groupPairsBuilt),
              static_cast<unsigned long long>(counts.primitives), static_cast<unsigned long long>(counts.anyHitQueries),
              static_cast<unsigned long long>(counts.firstStopQueries), cpuCol, gpuCol, speed, same);
  if (!gpuT.empty())
    std::printf("<!-- %s: %zu relations; last run's exact pass: %zu of %zu any-hit and %zu of %zu "
                "first-stop queries undecided by the filtered kernels; device build %.2f s = face-vertex %.2f + "
                "edge-edge %.2f + trees %.2f -->\n",
                label.c_str(), relationCount(gpuInfo), ct.anyHitExact, ct.anyHitQueries, ct.firstStopExact,
                ct.firstStopQueries, ct.buildSeconds, split.faceVertexSeconds, split.edgeEdgeSeconds,
                split.treeSeconds);
  std::fflush(stdout);
  return cpuT.empty() || gpuT.empty() || sameRelations(cpuInfo.actions, gpuInfo.actions);
}

int main(int argc, char** argv) {
  std::vector<int> sizes = {128, 512, 2048};
  int trianglesPerPart = 1000, runs = 3, cpuMaxParts = 512;
  std::vector<std::string> models;
  bool modelCpu = true;
  bool bucketedEdges = false;
  PreprocessParams params;
  params.sigma = 0;
  params.backend = "cpu";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--parts") sizes = parseList(v);
    else if (k == "--triangles-per-part") trianglesPerPart = std::stoi(v);
    else if (k == "--runs") runs = std::stoi(v);
    else if (k == "--cpu-max-parts") cpuMaxParts = std::stoi(v);
    else if (k == "--res") params.res = std::stoi(v);
    else if (k == "--stops") params.stops = std::stoi(v);
    else if (k == "--model") models.push_back(v);
    else if (k == "--model-cpu") modelCpu = v != "0";
    else if (k == "--edge-buckets") bucketedEdges = v != "0";
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  const std::string gpu = gpu::describeCudaDevice();
  const bool haveGpu = gpu::cudaUnavailableReason().empty();
  std::printf("CPU: %s, %u hardware threads; GPU: %s\n", cpuName().c_str(), std::thread::hardware_concurrency(),
              gpu.c_str());
  std::printf("blocking stage, synthetic engine at sigma=0 and --model files at the default parameters, res=%d, "
              "stops=%d, median of %d runs\n\n", params.res,
              params.stops, runs);
  std::printf("| parts | triangles | groups | group pairs | prims | any-hit rays | first-stop rays | CPU ref s | CUDA s "
              "(prefilter / host batches / device build / pack+transfers / filtered kernels + exact pass) | speed-up | "
              "identical |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  for (int parts : sizes) {
    samples::SyntheticEngineParams sp;
    sp.parts = parts;
    sp.segments = samples::syntheticEngineSegmentsFor(parts, static_cast<std::size_t>(parts) * trianglesPerPart);
    Assembly as = buildAssembly(samples::syntheticEngineParts(sp), "synthetic_engine", "memory");
    for (Part& p : as.parts)
      if (p.name == "crankcase") p.fixed = true;
    if (!runCase(std::to_string(parts), as, prepared(as, params, false), runs, parts <= cpuMaxParts, haveGpu, bucketedEdges))
      return 1;
  }
  // The real CAD rows, with the default parameters (the model's own σ, tolerance and contacts).
  for (const std::string& path : models) {
    PreprocessParams mp;
    mp.backend = "cpu";
    mp.res = params.res;
    mp.stops = params.stops;
    const Assembly as = loadAssembly(path);
    const std::string name = path.substr(path.find_last_of('/') + 1);
    if (!runCase(name, as, prepared(as, mp, true), runs, modelCpu, haveGpu, bucketedEdges)) return 1;
  }
  return 0;
}
