// SPEC §3: blocking relations are bit-identical between backends. Both run the one orchestration
// (engine/preprocess/cspace/blocking.h; its batching is checked in tests/engine/blocking/
// batching_test.cpp); here the CUDA caster is checked against the CPU caster on machines with a
// device and skipped (loudly) elsewhere.
#include <doctest/doctest.h>

#ifdef DISMANTLE_HAS_CUDA

#include <cstdio>

#include "engine/core/error.h"
#include "engine/preprocess/stages.h"
#include "engine/preprocess/cspace/blocking.h"
#include "gpu/cuda_backend.h"
#include "gpu/cuda_ray_caster.h"
#include "gpu_available.h"
#include "gpu_scene.h"
#include "samples/builders/samples.h"

using namespace dismantle;

namespace {

PreprocessParams smallParams(std::mt19937_64& rng) {
  PreprocessParams p;
  p.sigma = 0;
  p.res = (rng() % 2) ? 5 : 3;
  p.stops = 31 + static_cast<int>(rng() % 40);
  p.fovDeg = 2.0 + static_cast<double>(rng() % 8);
  p.backend = "cpu";
  return p;
}

// Runs `scenes` random scenes through the reference and `stage`; fails on the first difference.
void compareOnRandomScenes(std::uint64_t seed, int scenes, int maxParts,
                           const std::function<void(const Assembly&, StaticInfo&, TaskContext&)>& stage) {
  std::mt19937_64 rng(seed);
  std::size_t relations = 0, fixedScenes = 0;
  for (int s = 0; s < scenes; ++s) {
    const Assembly as = gputest::randomAssembly(rng, maxParts);
    const PreprocessParams params = smallParams(rng);
    const StaticInfo ref = gputest::runBlockingOnly(as, params, computeBlockingCpu);
    const StaticInfo got = gputest::runBlockingOnly(as, params, stage);
    const std::string diff = gputest::firstDifference(ref, got);
    INFO("scene " << s << " (seed " << seed << ", " << as.parts.size() << " parts)");
    REQUIRE_MESSAGE(diff.empty(), diff);
    relations += gputest::relationCount(ref);
    fixedScenes += as.parts[0].fixed;
  }
  MESSAGE(scenes << " scenes, " << relations << " blocking relations identical (" << fixedScenes
                 << " scenes with a fixed part)");
  CHECK(relations > static_cast<std::size_t>(scenes));  // the scenes do block each other
}

}  // namespace

TEST_CASE("CUDA blocking equals computeBlockingCpu on random scenes" * doctest::skip(!gputest::cudaUsable())) {
  compareOnRandomScenes(23, 120, 9, gpu::computeBlockingCuda);
}

TEST_CASE("CUDA blocking: small chunks and the host prefilter give the same relations" *
          doctest::skip(!gputest::cudaUsable())) {
  compareOnRandomScenes(31, 20, 9, [](const Assembly& as, StaticInfo& info, TaskContext& ctx) {
    gpu::CudaRayCaster caster;
    caster.setDevicePrefilter(false);
    cspace::BlockingOptions opt;
    opt.candidateBudget = 500;
    cspace::computeBlocking(as, info, ctx, opt, caster);
  });
}

// The device's C-space build (gpu/cuda_cspace_build.h) with a query region on every obstacle (the
// random scenes are below BlockingOptions::pruneFromCandidates, so by default none has one), and
// without culling; then the host's build with its trees uploaded. The same relations every time.
TEST_CASE("CUDA blocking: device-built obstacles with query regions or unculled, and host-built ones" *
          doctest::skip(!gputest::cudaUsable())) {
  auto withOptions = [](bool deviceBuild, bool cull, std::uint64_t pruneFrom) {
    return [=](const Assembly& as, StaticInfo& info, TaskContext& ctx) {
      gpu::CudaRayCaster caster;
      caster.setDeviceBuild(deviceBuild);
      cspace::BlockingOptions opt;
      opt.cull = cull;
      opt.pruneFromCandidates = pruneFrom;
      cspace::computeBlocking(as, info, ctx, opt, caster);
    };
  };
  SUBCASE("device build, a region on every obstacle") { compareOnRandomScenes(41, 40, 9, withOptions(true, true, 0)); }
  SUBCASE("device build, no culling") { compareOnRandomScenes(43, 20, 9, withOptions(true, false, 1u << 16)); }
  SUBCASE("host build") { compareOnRandomScenes(47, 20, 9, withOptions(false, true, 1u << 16)); }
}

// The device build's edge scan through the Gauss-map lists (the host's candidates) instead of
// every pair: the same relations on random scenes, with and without regions, and on the samples.
TEST_CASE("CUDA blocking: the bucketed edge scan gives the same relations" * doctest::skip(!gputest::cudaUsable())) {
  auto bucketed = [](std::uint64_t pruneFrom) {
    return [=](const Assembly& as, StaticInfo& info, TaskContext& ctx) {
      gpu::CudaRayCaster caster;
      caster.setBucketedEdges(true);
      cspace::BlockingOptions opt;
      opt.pruneFromCandidates = pruneFrom;
      cspace::computeBlocking(as, info, ctx, opt, caster);
    };
  };
  SUBCASE("random scenes") { compareOnRandomScenes(59, 60, 9, bucketed(1u << 16)); }
  SUBCASE("random scenes, a region on every obstacle") { compareOnRandomScenes(61, 30, 9, bucketed(0)); }
  SUBCASE("the bundled samples") {
    for (const samples::SampleSpec& spec : samples::allSamples()) {
      const Assembly as = samples::buildSample(spec);
      PreprocessParams params;
      params.sigma = 0;
      const StaticInfo ref = gputest::runBlockingOnly(as, params, computeBlockingCpu);
      const StaticInfo got = gputest::runBlockingOnly(as, params, bucketed(1u << 16));
      INFO(as.file);
      const std::string diff = gputest::firstDifference(ref, got);
      CHECK_MESSAGE(diff.empty(), diff);
    }
  }
}

// A device build that keeps more primitives than the device may hold is split by what each obstacle
// kept; one obstacle over the limit is a clear error. With a limit of 3000 primitives per build,
// most random scenes split (or name the pair that does not fit); the relations stay the same.
TEST_CASE("CUDA blocking: device builds over the memory limit are split, with the same relations" *
          doctest::skip(!gputest::cudaUsable())) {
  std::mt19937_64 rng(53);
  int split = 0, compared = 0, tooLarge = 0;
  for (int s = 0; s < 30; ++s) {
    const Assembly as = gputest::randomAssembly(rng, 9);
    const PreprocessParams params = smallParams(rng);
    const StaticInfo ref = gputest::runBlockingOnly(as, params, computeBlockingCpu);
    gpu::CudaRayCaster caster;
    caster.setPrimitiveLimit(3000);
    try {
      const StaticInfo got = gputest::runBlockingOnly(as, params, [&](const Assembly& a, StaticInfo& info, TaskContext& ctx) {
        cspace::computeBlocking(a, info, ctx, cspace::BlockingOptions{}, caster);
      });
      const std::string diff = gputest::firstDifference(ref, got);
      INFO("scene " << s);
      REQUIRE_MESSAGE(diff.empty(), diff);
      ++compared;
    } catch (const Error& e) {
      REQUIRE_MESSAGE(std::string(e.what()).find("more than the GPU's memory holds") != std::string::npos, e.what());
      ++tooLarge;
    }
    split += caster.timing().splitBatches > 0;
  }
  MESSAGE(compared << " scenes compared, " << split << " with split builds, " << tooLarge
                   << " with one obstacle over the limit");
  CHECK(split > 0);
  CHECK(compared > 5);
}

TEST_CASE("CUDA blocking equals computeBlockingCpu on the bundled samples and a small synthetic engine" *
          doctest::skip(!gputest::cudaUsable())) {
  std::vector<Assembly> models;
  for (const samples::SampleSpec& spec : samples::allSamples()) models.push_back(samples::buildSample(spec));
  samples::SyntheticEngineParams sp;
  sp.parts = 40;
  models.push_back(buildAssembly(samples::syntheticEngineParts(sp), "synthetic_engine", "memory"));
  models.back().parts[0].fixed = true;  // the crankcase
  for (const Assembly& as : models) {
    PreprocessParams params;
    params.sigma = 0;
    const StaticInfo ref = gputest::runBlockingOnly(as, params, computeBlockingCpu);
    const StaticInfo got = gputest::runBlockingOnly(as, params, gpu::computeBlockingCuda);
    INFO(as.file << ": " << as.parts.size() << " parts, " << gputest::relationCount(ref) << " relations");
    const std::string diff = gputest::firstDifference(ref, got);
    CHECK_MESSAGE(diff.empty(), diff);
    CHECK(gputest::relationCount(ref) > 0);
  }
}

TEST_CASE("CUDA blocking without a device is a clear error" * doctest::skip(gputest::cudaUsable())) {
  std::mt19937_64 rng(3);
  const Assembly as = gputest::randomAssembly(rng, 3);
  PreprocessParams params;
  params.sigma = 0;
  CHECK_THROWS_WITH_AS(gputest::runBlockingOnly(as, params, gpu::computeBlockingCuda),
                       doctest::Contains("CUDA backend: "), Error);
}

#else  // built without CUDA (DISMANTLE_WITH_CUDA=OFF or no nvcc): say so, never pass silently
TEST_CASE("SKIPPED: blocking_equality_test.cpp needs a build with CUDA (DISMANTLE_WITH_CUDA=ON)") {
  MESSAGE("SKIPPED: test_gpu was built without the CUDA backend; no GPU result is checked");
  WARN_MESSAGE(false, "built without CUDA");
}
#endif
