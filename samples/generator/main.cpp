// dismantle_samples_gen [OUT_DIR] [--only NAME] | --engine PARTS [--segments N | --triangles T] -o FILE
//                       | --real-scale COPIES [--data DIR] -o FILE
// Writes every sample to OUT_DIR/<name>.obj (default: the source tree's samples/), atomically
// (temporary file, then rename), so a failed run never leaves a half-written sample behind.
// With --engine it writes one synthetic engine of the given size instead (for benchmarks); with
// --real-scale the real-part scale model (real_scale.h) of COPIES copies of the data models read
// from DIR (default: the source tree's tests/data).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/io/load.h"
#include "engine/io/obj_writer.h"
#include "samples/builders/real_scale.h"
#include "samples/builders/samples.h"

namespace fs = std::filesystem;
using namespace dismantle;

namespace {

void writeAtomically(const Assembly& as, const fs::path& path) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    writeObj(out, as);
    out.flush();
    if (!out) throw std::runtime_error("write failed: " + tmp.string());
  }
  fs::rename(tmp, path);
}

int usage() {
  std::fprintf(stderr,
               "usage: dismantle_samples_gen [OUT_DIR] [--only NAME]\n"
               "       dismantle_samples_gen --engine PARTS [--segments N | --triangles T] -o FILE.obj\n"
               "       dismantle_samples_gen --real-scale COPIES [--data DIR] -o FILE.obj\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    fs::path outDir = fs::path(DISMANTLE_SOURCE_DIR) / "samples";
    std::string only, outFile;
    long engineParts = -1, segments = -1, triangles = -1, realCopies = -1;
    std::string dataDir = std::string(DISMANTLE_SOURCE_DIR) + "/tests/data";
    for (std::size_t i = 0; i < args.size(); ++i) {
      auto value = [&]() -> std::string {
        if (i + 1 >= args.size()) throw std::invalid_argument(args[i] + " needs a value");
        return args[++i];
      };
      if (args[i] == "--only") only = value();
      else if (args[i] == "--engine") engineParts = std::stol(value());
      else if (args[i] == "--segments") segments = std::stol(value());
      else if (args[i] == "--triangles") triangles = std::stol(value());
      else if (args[i] == "-o") outFile = value();
      else if (args[i] == "--real-scale") realCopies = std::stol(value());
      else if (args[i] == "--data") dataDir = value();
      else if (!args[i].empty() && args[i][0] == '-') return usage();
      else outDir = args[i];
    }
    if (engineParts >= 0) {
      if (outFile.empty()) return usage();
      samples::SyntheticEngineParams p;
      p.parts = static_cast<int>(engineParts);
      if (triangles > 0) p = samples::syntheticEngineParamsFor(p.parts, static_cast<std::size_t>(triangles));
      else if (segments > 0) p.segments = static_cast<int>(segments);
      Assembly as = buildAssembly(samples::syntheticEngineParts(p), outFile, "memory");
      writeAtomically(as, outFile);
      std::printf("%s: %zu parts, %zu triangles (segments %d, piston levels %d)\n", outFile.c_str(), as.parts.size(),
                  as.triangleCount(), p.segments, p.pistonLevels);
      return 0;
    }
    if (realCopies >= 0) {
      if (outFile.empty() || realCopies == 0) return usage();
      std::vector<Assembly> sources;
      for (const std::string& path : samples::realScaleSources(dataDir)) sources.push_back(loadAssembly(path));
      Assembly as = buildAssembly(samples::realScaleParts(sources, static_cast<int>(realCopies)), outFile, "memory");
      writeAtomically(as, outFile);
      std::printf("%s: %zu parts, %zu groups, %zu triangles (%ld copies of the data models)\n", outFile.c_str(),
                  as.parts.size(), as.groups.size(), as.triangleCount(), realCopies);
      return 0;
    }
    fs::create_directories(outDir);
    for (const samples::SampleSpec& s : samples::allSamples()) {
      if (!only.empty() && s.name != only) continue;
      const Assembly as = samples::buildSample(s);
      const fs::path path = outDir / (s.name + ".obj");
      writeAtomically(as, path);
      std::printf("%s: %zu parts, %zu groups, %zu triangles\n", path.string().c_str(), as.parts.size(), as.groups.size(),
                  as.triangleCount());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dismantle_samples_gen: %s\n", e.what());
    return 1;
  }
}
