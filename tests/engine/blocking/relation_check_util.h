#pragma once
// Blocking relations of a computed StaticInfo checked against exact sweeps of its own shrunk
// meshes (start_sweep_oracle.h), on random samples: singular sample rays and dual chains
// (issues 18, 19; SPEC §3.6–3.7). The relations must be exact (blocking without fixed-part
// occlusion, whose filled-in dead samples and stops are conservative by design).
#include <cstdint>
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/preprocess/static_info.h"

namespace dismantle::test {

struct Tally {
  int singular = 0, primaries = 0, secondaries = 0, falseFree = 0, falseBlocked = 0;
  std::vector<std::string> errors;  // the first few, in words
  void wrong(bool falselyFree, const std::string& what);
};

// `samples` random (A, dual, B, stop) tuples: the primary's first blocked stop by bounded sweeps
// a hair short of (f − 1)·Δ (free) and a hair past f·Δ (blocked); stop k's secondary set
// membership by a ray from the displaced start. Half the B's are listed primary blockers, half
// any part near A.
void checkDualChains(const Assembly& as, const StaticInfo& info, std::uint64_t seed, int samples,
                     const std::string& label, Tally& tally);

// `samples` random (A, singular action, B) triples: every sample ray's mask bit against the ray
// sweep of A from its place.
void checkSingularMasks(const Assembly& as, const StaticInfo& info, std::uint64_t seed, int samples,
                        const std::string& label, Tally& tally);

// DISMANTLE_ORACLE_SAMPLES when set, else fallback.
int samplesPerScene(int fallback);

// The pipeline with default parameters (CPU), its blocking stage exact: no fixed-part occlusion,
// whose filled-in dead samples and stops are conservative by design.
StaticInfo preprocessExactly(const Assembly& as, const std::string& name);

// The ../shared/data models the oracle tests run on, relative to testDataDir(): the four small
// ones, and 2CylinderEngine and the beam assembly too when the environment variable `allVar` is
// "all" (minutes: the long form).
std::vector<std::string> dataModels(const char* allVar);

// tests/data: DISMANTLE_TEST_DATA_DIR when set (a copy of the tree elsewhere, e.g. the device
// machine), else the source tree's.
std::string testDataDir();

}  // namespace dismantle::test
