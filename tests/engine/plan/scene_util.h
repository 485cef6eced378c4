#pragma once
// Test scenes for planning: parts made of axis-aligned boxes (with gaps, so the meshes stand in
// for shrunk ones), static information computed by a slow sweep-based oracle of SPEC §3.4–3.9 on
// the six world axes, and a replay checker for plans. Also random synthetic static information
// (no geometry) for the fast-vs-naive and edit tests.
#include <random>
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/plan/planner.h"
#include "engine/preprocess/static_info.h"

namespace dismantle::test {

struct BoxSpec {
  Vec3 lo, hi;
};
struct PartSpec {
  std::string name;
  std::vector<BoxSpec> boxes;
  bool fixed = false;
};

Mesh boxesMesh(const std::vector<BoxSpec>& boxes);
Assembly buildScene(const std::vector<PartSpec>& parts);

// SPEC §3.4–3.9 by brute-force sweeps of the meshes (σ = 0): singular masks per sample, dual
// primary first-blocked stops and secondary stop ranges, unities. World axes only.
StaticInfo sweepStaticInfo(const Assembly& as, int res = 3, int stops = 32, double fovDeg = 2.0);

// Replays the plan's sequence: each step's motion (the chosen sample direction, the dual's
// primary leg then secondary ray, the extended legs) is swept against every part still present in
// the step's context (the parent partition's other parts). Returns "" or the first collision.
std::string replayCollision(const Planner& planner, const PlanResult& plan);

// n unit cubes in a row with hand-written singular actions (one sample: res 1, 8 stops), for
// planner tests that state the blocking relations themselves.
struct HandScene {
  Assembly as;
  StaticInfo info;
  explicit HandScene(int n) {
    std::vector<PartSpec> specs;
    for (int i = 0; i < n; ++i)
      specs.push_back({"p" + std::to_string(i), {{Vec3(2.0 * i, 0, 0), Vec3(2.0 * i + 1, 1, 1)}}});
    as = buildScene(specs);
    info.params.res = 1;
    info.params.stops = 8;
    info.diameter = as.diameter;
    info.delta = as.diameter / 8;
    info.fixed.assign(n, false);
    info.separator.assign(n, false);
    info.actions.resize(n);
  }
  void fix(int i) {
    info.fixed[i] = true;
    info.actions[i] = {};
  }
  void singular(int i, const Vec3& d, std::vector<int> blockers) {
    SingularAction a{d, {}};
    for (int b : blockers) a.blockers.push_back({b, 1});
    info.actions[i].singular.push_back(a);
  }
};

int partitionOf(const Planner& p, const std::string& partName);

// Random static information without geometry: n parts on a line-ish layout, each with a few
// singular and dual actions whose blockers are random nearby parts.
struct SyntheticScene {
  Assembly as;
  StaticInfo info;
};
// n unit cubes in a row along x (gaps of 1), the first fixedCount fixed, static information with
// res 3 and `stops` stops but no actions yet (the callers add their own).
SyntheticScene rowOfCubes(int n, int fixedCount, const std::string& prefix, int stops);
SyntheticScene randomSynthetic(int n, std::mt19937& rng, int fixedCount = 1);

// A random synthetic problem with a few fused groups of root children, sometimes a group holding
// a fused one (deeper nesting), and `required` random movable leaves required (nested partitions
// in the plan when one lies inside a fused group).
struct NestedProblem {
  SyntheticScene s;
  Planner p;
  NestedProblem(std::mt19937& rng, int required);
};

// An oblique view from above (explosion.h's screen separation), along none of the world axes the
// synthetic actions use.
ExplosionView obliqueView();

}  // namespace dismantle::test
