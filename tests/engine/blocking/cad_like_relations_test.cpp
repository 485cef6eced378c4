// Issue 18: blocking relations true on CAD-like meshes. Random scenes of per-face tessellated,
// cracked and jittered solids, thin curved shells clipped on pins, parts nested in a channel,
// and open surfaces (bores and sleeves without caps) go through the whole pipeline with the
// default parameters (crack repair, shrinking), then every sampled relation is compared with an
// independent exact sweep of the exported shrunk meshes (relation_check_util.h). Counts:
// DISMANTLE_ORACLE_SAMPLES per scene (default 120); the long form is in tests/bench/RESULTS.md.
#include <doctest/doctest.h>

#include <random>

#include "cad_like_util.h"
#include "engine/core/task.h"
#include "engine/preprocess/cspace/blocking.h"
#include "engine/preprocess/pipeline.h"
#include "engine/preprocess/stages.h"
#include "relation_check_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

int scenesToRun() {
  const char* v = std::getenv("DISMANTLE_CAD_SCENES");
  return v ? std::max(1, std::atoi(v)) : 12;
}

}  // namespace

TEST_CASE("blocking relations equal exact sweeps on CAD-like scenes (crack repair and shrinking on)") {
  std::mt19937_64 rng(18);
  Tally total;
  const int scenes = scenesToRun();
  for (int s = 0; s < scenes; ++s) {
    std::vector<RawPart> parts = cadLikeScene(rng, s % 5);
    Assembly as = buildAssembly(parts, "cad-like", "memory");
    if (s % 3 == 0) as.parts[0].fixed = true;
    const StaticInfo info = preprocessExactly(as, "cad-like");
    Tally t;
    const std::string label = "scene " + std::to_string(s) + " (kind " + std::to_string(s % 5) + ")";
    checkSingularMasks(as, info, 100 + s, samplesPerScene(120), label, t);
    checkDualChains(as, info, 200 + s, samplesPerScene(120), label, t);
    for (const std::string& e : t.errors) MESSAGE(e);
    total.singular += t.singular;
    total.primaries += t.primaries;
    total.secondaries += t.secondaries;
    total.falseFree += t.falseFree;
    total.falseBlocked += t.falseBlocked;
  }
  MESSAGE(scenes << " scenes: " << total.singular << " singular samples, " << total.primaries << " primaries, "
                 << total.secondaries << " secondary stops; " << total.falseFree << " false free, "
                 << total.falseBlocked << " false blocked");
  CHECK(total.singular > 0);
  CHECK(total.falseFree == 0);
  CHECK(total.falseBlocked == 0);
}
