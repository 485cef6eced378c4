// Blocking relations against exact sweeps of the product's own shrunk meshes (issues 18, 19;
// SPEC §3.6–3.7, thesis §3.3.5): random samples on random touching / overlapping scenes, on every
// sample and on the small ../shared/data models (default parameters: crack repair, shrinking):
//  * singular: each sample ray's mask bit equals the ray sweep of A from its place;
//  * primary: the first blocked stop f of B — A travels (f − 1)·Δ along p without touching B
//    (a hair short of it), and does touch B by f·Δ (a hair past it); a part not listed lets A
//    travel (n − 1)·Δ;
//  * secondary: B is in stop k's set iff A, moved by k·Δ along p, then moving along s hits B.
// Both counting contact or overlap at the start (start_sweep_oracle.h). Blocking runs exactly
// (no fixed-part occlusion, whose filled-in stops are conservative by design). Sample counts:
// DISMANTLE_ORACLE_SAMPLES per scene (default 120; the long form in tests/bench/RESULTS.md).
#include <doctest/doctest.h>

#include <cstdlib>
#include <random>

#include "engine/core/task.h"
#include "engine/io/load.h"
#include "engine/preprocess/cspace/blocking.h"
#include "engine/preprocess/pipeline.h"
#include "engine/preprocess/stages.h"
#include "relation_check_util.h"
#include "samples/builders/samples.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

void report(const Tally& t, const std::string& label) {
  MESSAGE(label << ": " << t.singular << " singular samples, " << t.primaries << " primaries, " << t.secondaries
                << " secondary stops, " << t.falseFree << " false free, " << t.falseBlocked << " false blocked");
  for (const std::string& e : t.errors) MESSAGE(e);
  CHECK(t.falseFree == 0);
  CHECK(t.falseBlocked == 0);
}

// Parts on a grid of whole numbers: boxes and L-prisms that touch face to face, edge to edge,
// or overlap (σ = 0: these meshes are the shrunk ones).
SceneSpec touchingScene(std::mt19937_64& rng) {
  auto U = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  SceneSpec spec;
  const int parts = U(2, 5);
  for (int i = 0; i < parts; ++i) {
    RawPart p;
    p.name = "p" + std::to_string(i);
    if (U(0, 3) == 0) {
      p.mesh = lPrismMesh(1.0, U(1, 3));
    } else {
      p.mesh = boxMesh(Vec3::Zero(), Vec3(U(1, 3), U(1, 3), U(1, 3)));
    }
    p.t = Vec3(U(0, 3), U(0, 3), U(0, 3));
    spec.parts.push_back(p);
  }
  spec.fixed.assign(spec.parts.size(), false);
  if (U(0, 2) == 0) spec.fixed[0] = true;
  return spec;
}

}  // namespace

TEST_CASE("blocking relations equal exact sweeps on random touching and overlapping scenes") {
  std::mt19937_64 rng(19);
  Tally t;
  int starts = 0;
  for (int s = 0; s < 40; ++s) {
    PreparedScene ps = prepareScene(touchingScene(rng), 3, 2.0, 16);
    NullTaskContext ctx;
    cspace::computeBlocking(ps.as, ps.info, ctx, cspace::BlockingOptions{true, false});
    for (const PartActions& pa : ps.info.actions)
      for (const DualAction& d : pa.dual)
        for (const PrimaryBlocker& pb : d.primaryBlockers) starts += pb.firstBlockedStop == 1;
    checkSingularMasks(ps.as, ps.info, 2000 + s, samplesPerScene(120) / 8, "touching scene " + std::to_string(s), t);
    checkDualChains(ps.as, ps.info, 1000 + s, samplesPerScene(120) / 4, "touching scene " + std::to_string(s), t);
  }
  report(t, "touching scenes");
  CHECK(starts > 0);  // the scenes do start in contact
}

TEST_CASE("blocking relations equal exact sweeps on every sample") {
  for (const samples::SampleSpec& spec : samples::allSamples()) {
    const Assembly as = samples::buildSample(spec);
    const StaticInfo info = preprocessExactly(as, spec.name);
    Tally t;
    checkSingularMasks(as, info, 5, samplesPerScene(120) / 2, spec.name, t);
    checkDualChains(as, info, 7, samplesPerScene(120), spec.name, t);
    report(t, spec.name);
  }
}

TEST_CASE("blocking relations equal exact sweeps on the small data models") {
  // DISMANTLE_ORACLE_MODELS=all adds 2CylinderEngine and the beam assembly (minutes: the long form).
  const std::string data = testDataDir();
  for (const std::string& m : dataModels("DISMANTLE_ORACLE_MODELS")) {
    const Assembly as = loadAssembly(data + "/" + m);
    const StaticInfo info = preprocessExactly(as, m);
    Tally t;
    checkSingularMasks(as, info, 13, samplesPerScene(120) / 2, m, t);
    checkDualChains(as, info, 11, samplesPerScene(120), m, t);
    report(t, m);
  }
}
