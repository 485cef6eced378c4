// SPEC §3: the shrunk shapes are bit-identical between backends. The CUDA backend computes the
// safety radii of mesh shrinking (gpu/cuda_safety_radius.h) with the CPU's own function; here
// whole shrinkings are compared, vertex for vertex, on random blobs, sample-like shapes with thin
// walls and open edges, the bundled samples and a synthetic engine at the default σ. Skipped
// (loudly) without a device.
#include <doctest/doctest.h>

#ifdef DISMANTLE_HAS_CUDA

#include <cstring>
#include <random>

#include "engine/core/error.h"
#include "engine/preprocess/shrink.h"
#include "engine/preprocess/stages.h"
#include "gpu/cuda_backend.h"
#include "gpu/cuda_safety_radius.h"
#include "gpu_available.h"
#include "samples/builders/samples.h"
#include "tests/engine/geometry/test_shapes.h"

using namespace dismantle;

namespace {

// Index of the first vertex whose coordinates differ in any bit, or -1.
long firstDifferentVertex(const Mesh& a, const Mesh& b) {
  if (a.vertices.size() != b.vertices.size()) return 0;
  for (std::size_t v = 0; v < a.vertices.size(); ++v)
    if (std::memcmp(a.vertices[v].data(), b.vertices[v].data(), 3 * sizeof(double)) != 0) return static_cast<long>(v);
  return -1;
}

std::size_t movedVertices(const Mesh& original, const Mesh& shrunk) {
  std::size_t n = 0;
  for (std::size_t v = 0; v < original.vertices.size(); ++v) n += original.vertices[v] != shrunk.vertices[v];
  return n;
}

}  // namespace

TEST_CASE("CUDA safety radii shrink meshes as the CPU does, bit for bit" * doctest::skip(!gputest::cudaUsable())) {
  std::mt19937 rng(61);
  std::vector<std::pair<std::string, Mesh>> meshes = {
      {"hex nut", test::ringPrism(6, 1.0, 24, 0.5, 0.8)},
      {"thin-walled tube", test::ringPrism(32, 1.0, 32, 0.97, 1.0)},
      {"flat plate", test::boxMesh(Vec3(0, 0, 0), Vec3(2, 1, 0.1), 6)},
  };
  for (int k = 0; k < 12; ++k) meshes.push_back({"blob " + std::to_string(k), test::randomBlob(rng, 1 + k % 4)});
  Mesh open = test::icosphere(3);  // a sphere with a hole: irregular vertices stay, no inside test
  open.triangles.resize(open.triangles.size() - 7);
  meshes.push_back({"open sphere", open});
  gpu::CudaSafetyRadii cuda;
  std::size_t moved = 0, vertices = 0;
  for (const auto& [name, mesh] : meshes) {
    for (const double sigma : {0.02, 0.1}) {
      CAPTURE(name);
      CAPTURE(sigma);
      NullTaskContext ctx;
      const double cap = sigma * mesh.bbox().diagonal();
      ShrinkReport cpuRep, gpuRep;
      const Mesh ref = shrinkMesh(mesh, cap, 20, ctx, &cpuRep);
      const Mesh got = shrinkMesh(mesh, cap, 20, ctx, &gpuRep, 0.0, 1.0, &cuda);
      REQUIRE(firstDifferentVertex(ref, got) == -1);
      CHECK(cpuRep.revertedMoves == gpuRep.revertedMoves);
      CHECK(cpuRep.iterationsWithMoves == gpuRep.iterationsWithMoves);
      moved += movedVertices(mesh, ref);
      vertices += mesh.vertices.size();
    }
  }
  MESSAGE(meshes.size() << " meshes at two σ: " << moved << " of " << vertices << " vertices moved, all identical; "
                        << cuda.timing().calls << " device calls over " << cuda.timing().faces << " faces");
  CHECK(moved > vertices / 4);  // the meshes do shrink
}

TEST_CASE("CUDA shrinking stage equals shrinkShapes on the bundled samples and a synthetic engine" *
          doctest::skip(!gputest::cudaUsable())) {
  std::vector<Assembly> models;
  for (const samples::SampleSpec& spec : samples::allSamples()) models.push_back(samples::buildSample(spec));
  samples::SyntheticEngineParams sp;
  sp.parts = 64;
  models.push_back(buildAssembly(samples::syntheticEngineParts(sp), "synthetic_engine", "memory"));
  for (const Assembly& as : models) {
    CAPTURE(as.file);
    const PreprocessParams params;  // the default σ, λ and tolerance
    NullTaskContext ctx;
    const std::vector<Mesh> ref = shrinkShapes(as, params, ctx);
    const std::vector<Mesh> got = gpu::shrinkShapesCuda(as, params, ctx);
    REQUIRE(ref.size() == got.size());
    std::size_t moved = 0;
    for (std::size_t g = 0; g < ref.size(); ++g) {
      CAPTURE(g);
      CHECK(firstDifferentVertex(ref[g], got[g]) == -1);
      moved += movedVertices(as.groups[g].shape, ref[g]);
    }
    MESSAGE(as.file << ": " << ref.size() << " groups, " << moved << " vertices moved, identical");
    CHECK(moved > 0);
  }
}

TEST_CASE("CUDA shrinking without a device is a clear error" * doctest::skip(gputest::cudaUsable())) {
  const Assembly as = samples::buildSample(samples::allSamples().front());
  NullTaskContext ctx;
  CHECK_THROWS_WITH_AS(gpu::shrinkShapesCuda(as, PreprocessParams{}, ctx), doctest::Contains("CUDA backend: "), Error);
}

#else  // built without CUDA (DISMANTLE_WITH_CUDA=OFF or no nvcc): say so, never pass silently
TEST_CASE("SKIPPED: shrink_equality_test.cpp needs a build with CUDA (DISMANTLE_WITH_CUDA=ON)") {
  MESSAGE("SKIPPED: test_gpu was built without the CUDA backend; no GPU result is checked");
  WARN_MESSAGE(false, "built without CUDA");
}
#endif
