// The synthetic engine hits the requested part and triangle counts and is a valid assembly.
#include <doctest/doctest.h>

#include "mesh_checks_util.h"
#include "samples/builders/samples.h"

using namespace dismantle;

TEST_CASE("synthetic engine: exact part counts, predicted triangle counts, few distinct meshes") {
  for (int parts : {10, 11, 18, 19, 100, 512, 1000}) {
    for (samples::SyntheticEngineParams p : {samples::SyntheticEngineParams{parts, 24, 1}, {parts, 48, 3}}) {
      CAPTURE(parts);
      CAPTURE(p.segments);
      const Assembly as = buildAssembly(samples::syntheticEngineParts(p), "engine", "memory");
      CHECK(static_cast<int>(as.parts.size()) == parts);
      CHECK(as.triangleCount() == samples::syntheticEngineTriangles(p));
      CHECK(as.meshes.size() == (((parts - 1) % 9) ? 7u : 6u));
      CHECK(as.groups.size() == as.meshes.size());
      CHECK(as.warnings.empty());
    }
  }
  CHECK_THROWS(samples::syntheticEngineParts({9, 24}));
  CHECK_THROWS(samples::syntheticEngineParts({100, 30, 1}));
  CHECK_THROWS(samples::syntheticEngineParts({100, 24, 0}));
}

TEST_CASE("synthetic engine: the tessellation reaches the requested triangle budgets") {
  struct Case {
    int parts;
    std::size_t triangles;
  };
  for (Case c : {Case{512, 537'385}, Case{10'000, 10'000'000}, Case{1000, 1'000'000}, Case{10'000, 5'000'000}}) {
    CAPTURE(c.parts);
    CAPTURE(c.triangles);
    const samples::SyntheticEngineParams p = samples::syntheticEngineParamsFor(c.parts, c.triangles);
    CHECK(p.parts == c.parts);
    const double t = static_cast<double>(samples::syntheticEngineTriangles(p));
    CHECK(std::abs(t - static_cast<double>(c.triangles)) <= 0.01 * static_cast<double>(c.triangles));
  }
  // The segments-only choice is the multiple of 24 closest to the budget.
  const int seg = samples::syntheticEngineSegmentsFor(512, 537'385);
  CHECK(seg % 24 == 0);
  const auto err = [](int n) { return std::abs(static_cast<double>(samples::syntheticEngineTriangles({512, n, 1})) - 537'385.0); };
  CHECK(err(seg) <= err(seg + 24));
  if (seg > 24) CHECK(err(seg) <= err(seg - 24));
  // Below the coarsest tessellation the coarsest is used.
  const samples::SyntheticEngineParams coarse = samples::syntheticEngineParamsFor(10'000, 1000);
  CHECK(coarse.segments == 24);
  CHECK(coarse.pistonLevels == 1);
}

TEST_CASE("synthetic engine: closed meshes, no overlaps, and the unit comes apart bolts, head, valves, piston") {
  const Assembly as = buildAssembly(samples::syntheticEngineParts({30, 48, 2}), "engine", "memory");
  for (const PartGroup& g : as.groups) CHECK(testing::closedOrientedProblem(g.shape) == "");
  CHECK(testing::firstOverlap(as, 1e-6 * as.diameter) == "");
  using testing::blockerOf;
  const Vec3 Z(0, 0, 1);
  const std::vector<std::string> bolts = {"head_bolt_1_1", "head_bolt_1_2", "head_bolt_1_3", "head_bolt_1_4"};
  for (const auto& b : bolts) CHECK(blockerOf(as, b, Z) == "");
  CHECK(blockerOf(as, "head_1", Z).rfind("head_bolt_1_", 0) == 0);
  CHECK(blockerOf(as, "head_1", Z, bolts) == "");
  CHECK(blockerOf(as, "intake_valve_1", Z) == "head_1");
  CHECK(blockerOf(as, "piston_1", Z).find("valve_1") != std::string::npos);
  std::vector<std::string> above = bolts;
  above.insert(above.end(), {"head_1", "intake_valve_1", "exhaust_valve_1"});
  CHECK(blockerOf(as, "piston_1", Z, above) == "");
  CHECK(blockerOf(as, "piston_1", -Z) == "crankcase");
  CHECK(blockerOf(as, "block_1", Z) != "");
  above.push_back("piston_1");
  CHECK(blockerOf(as, "block_1", Z, above) == "");
  CHECK(blockerOf(as, "dowel_1", Z) == "");
}
