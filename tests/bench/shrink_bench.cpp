// Mesh shrinking and contacts timings (tests/bench/RESULTS.md, section "Shrinking and contacts").
//   shrink_bench            random blobs of ~1K / 20K / 80K triangles, then the synthetic
//                           engine at 512 parts (~500K triangles) end to end
//   shrink_bench --quick    the two smallest blobs and a 128-part engine
// Prints a Markdown table; times are "wall / CPU" seconds with all TBB threads.
#include <tbb/info.h>

#include <chrono>
#include <ctime>
#include <string>
#include <cstdio>
#include <cstring>
#include <random>

#include "engine/preprocess/shrink.h"
#include "engine/preprocess/stages.h"
#include "samples/builders/samples.h"
#include "tests/engine/geometry/test_shapes.h"

using namespace dismantle;

namespace {

// Wall-clock and process CPU seconds (all threads): the dev VM is shared, so wall time alone
// says more about the neighbours than about the code.
struct Timer {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
  std::string str() const {
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    const double c = double(std::clock() - cpu) / CLOCKS_PER_SEC;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f / %.3f", w, c);
    return buf;
  }
};

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::printf("threads: %d\n\n", tbb::info::default_concurrency());
  std::printf("| input | triangles | shrink σ=0.02 λ=20, wall / CPU (s) | rounds with moves | reverted moves | max move / cap | contacts, wall / CPU (s) | contact pairs |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  NullTaskContext ctx;
  std::mt19937 rng(1);
  const std::vector<int> subdivisions = quick ? std::vector<int>{3, 5} : std::vector<int>{3, 5, 6};
  for (int s : subdivisions) {
    const Mesh blob = test::randomBlob(rng, s, 0.3);
    const double cap = 0.02 * blob.bbox().diagonal();
    ShrinkReport rep;
    const Timer t0;
    shrinkMesh(blob, cap, 20, ctx, &rep);
    const std::string ts = t0.str();
    // Contacts of two copies of the blob, one shifted to touch the other's bbox side.
    std::vector<RawPart> raw(2);
    raw[0].name = "a";
    raw[0].mesh = blob;
    raw[1].name = "b";
    raw[1].mesh = blob;
    raw[1].t = Vec3(blob.bbox().hi.x() - blob.bbox().lo.x() - 0.05, 0, 0);
    const Assembly as = buildAssembly(raw, "memory", "memory");
    const Timer t1;
    const auto pairs = computeContacts(as, 0.001 * as.diameter, ctx);
    const std::string tc = t1.str();
    std::printf("| random blob (subdivision %d), 2 copies for contacts | %zu | %s | %d | %zu | %.3f | %s | %zu |\n", s,
                blob.triangleCount(), ts.c_str(), rep.iterationsWithMoves, rep.revertedMoves, rep.maxDisplacement / cap,
                tc.c_str(), pairs.size());
    std::fflush(stdout);
  }
  if (!quick) {
    // The Aviation Engine's worst case for shrinking: ~94 distinct meshes (every one its own
    // group) of ~5K triangles; blobs on a 5×5×4 grid whose neighbours touch or nearly touch.
    std::vector<RawPart> raw;
    for (int i = 0; i < 94; ++i) {
      RawPart p;
      p.name = "blob" + std::to_string(i);
      p.mesh = test::randomBlob(rng, 4, 0.3);
      p.t = Vec3(2.2 * (i % 5), 2.2 * ((i / 5) % 5), 2.2 * (i / 25));
      raw.push_back(std::move(p));
    }
    const Assembly as = buildAssembly(std::move(raw), "memory", "memory");
    const Timer t0;
    shrinkShapes(as, PreprocessParams{}, ctx);
    const std::string ts = t0.str();
    const Timer t1;
    const auto pairs = computeContacts(as, 0.001 * as.diameter, ctx);
    const std::string tc = t1.str();
    std::printf("| 94 distinct random blobs (subdivision 4), %zu groups | %zu | %s | | | | %s | %zu |\n", as.groups.size(),
                as.triangleCount(), ts.c_str(), tc.c_str(), pairs.size());
    std::fflush(stdout);
  }
  for (int parts : quick ? std::vector<int>{128} : std::vector<int>{128, 512}) {
    samples::SyntheticEngineParams p;
    p.parts = parts;
    p.segments = samples::syntheticEngineSegmentsFor(parts, parts * 1050);
    const Assembly as = buildAssembly(samples::syntheticEngineParts(p), "memory", "memory");
    std::size_t groupTris = 0;
    for (const PartGroup& g : as.groups) groupTris += g.shape.triangleCount();
    PreprocessParams params;
    const Timer t0;
    const auto shrunk = shrinkShapes(as, params, ctx);
    const std::string ts = t0.str();
    const Timer t1;
    const auto pairs = computeContacts(as, 0.001 * as.diameter, ctx);
    const std::string tc = t1.str();
    std::printf("| synthetic engine, %d parts, %zu groups (%zu group triangles) | %zu | %s | | | | %s | %zu |\n", parts,
                as.groups.size(), groupTris, as.triangleCount(), ts.c_str(), tc.c_str(), pairs.size());
    std::fflush(stdout);
  }
  return 0;
}
