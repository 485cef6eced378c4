// Benchmark of the blocking stage (SPEC §3.5–3.8) on the synthetic engine at growing sizes.
// Prints a Markdown table for tests/bench/RESULTS.md. Shrinking (the real stage) runs first so the
// meshes have gaps; only the blocking stage is timed.
//
//   blocking_bench [--parts 32,128,512] [--triangles-per-part 1050] [--unique] [--no-occlusion]
//   --unique        every part its own group (scale 1 + 1e-5·index): no C-space reuse
//   --no-occlusion  all relations exact (no fixed-part occlusion)
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "engine/preprocess/cspace/blocking.h"
#include "engine/preprocess/stages.h"
#include "samples/builders/samples.h"

using namespace dismantle;

int main(int argc, char** argv) {
  std::vector<int> sizes = {32, 128, 512};
  double triPerPart = 1050;
  bool unique = false, occlusion = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--parts") && i + 1 < argc) {
      sizes.clear();
      std::stringstream ss(argv[++i]);
      std::string tok;
      while (std::getline(ss, tok, ',')) sizes.push_back(std::stoi(tok));
    } else if (!std::strcmp(argv[i], "--triangles-per-part") && i + 1 < argc) {
      triPerPart = std::stod(argv[++i]);
    } else if (!std::strcmp(argv[i], "--unique")) {
      unique = true;
    } else if (!std::strcmp(argv[i], "--no-occlusion")) {
      occlusion = false;
    } else {
      std::fprintf(stderr, "usage: %s [--parts N,N,...] [--triangles-per-part T] [--unique] [--no-occlusion]\n", argv[0]);
      return 2;
    }
  }
  std::printf("threads: %d; %s groups; occlusion %s\n\n", tbb::info::default_concurrency(),
              unique ? "unique" : "shared", occlusion ? "on" : "off");
  std::printf("| parts | triangles | groups | singular / dual actions | part pairs (box) | C-spaces built | "
              "cull tri / quad | exact rays | dead (filled) | shrink s | blocking s |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int n : sizes) {
    samples::SyntheticEngineParams sp;
    sp.parts = n;
    sp.segments = samples::syntheticEngineSegmentsFor(n, static_cast<std::size_t>(triPerPart * n));
    std::vector<RawPart> raw = samples::syntheticEngineParts(sp);
    if (unique)
      for (std::size_t k = 0; k < raw.size(); ++k) raw[k].R = raw[k].R * (1.0 + 1e-5 * static_cast<double>(k + 1));
    const Assembly as = buildAssembly(raw, "synthetic", "memory");
    PreprocessParams params;
    params.fixed = {"crankcase"};
    NullTaskContext ctx;
    StaticInfo info;
    info.params = params;
    const auto t0 = std::chrono::steady_clock::now();
    info.shrunkShapes = shrinkShapes(as, params, ctx);
    const auto t1 = std::chrono::steady_clock::now();
    prepareActions(as, params, info);
    info.diameter = as.diameter;
    info.delta = as.diameter / params.stops;
    std::size_t ns = 0, nd = 0;
    for (const PartActions& a : info.actions) ns += a.singular.size(), nd += a.dual.size();
    cspace::BlockingStats st;
    cspace::BlockingOptions opt;
    opt.occlusion = occlusion;
    cspace::computeBlocking(as, info, ctx, opt, &st);
    const auto t2 = std::chrono::steady_clock::now();
    const double cullT = 100.0 * (1.0 - static_cast<double>(st.cull.keptTriangles) / static_cast<double>(st.cull.candidateTriangles));
    const double cullQ = 100.0 * (1.0 - static_cast<double>(st.cull.keptQuads) / static_cast<double>(st.cull.candidateQuads));
    std::printf("| %d | %zu | %zu | %zu / %zu | %llu | %llu | %.2f%% / %.2f%% | %llu | %llu | %.1f | %.1f |\n", n,
                as.triangleCount(), as.groups.size(), ns, nd, static_cast<unsigned long long>(st.partPairs),
                static_cast<unsigned long long>(st.groupPairsBuilt), cullT, cullQ,
                static_cast<unsigned long long>(st.raysCast), static_cast<unsigned long long>(st.deadSkipped),
                std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count());
    std::fflush(stdout);
  }
  return 0;
}
