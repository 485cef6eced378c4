// What samples/README.md says about the press, checked by brute-force motion on the original
// meshes (parts moved in small steps, every position tested for volume overlap).
#include <doctest/doctest.h>

#include "mesh_checks_util.h"
#include "samples/builders/samples.h"

using namespace dismantle;

namespace {

struct Press {
  Assembly as = samples::buildSample(samples::sampleByName("press"));
  int id(const std::string& n) const {
    auto i = as.findPart(n);
    REQUIRE_MESSAGE(i.has_value(), n);
    return *i;
  }
  std::string blocker(const std::string& part, const Vec3& d, std::vector<std::string> gone = {},
                      const Vec3& start = Vec3::Zero()) const {
    std::vector<int> g;
    for (const auto& n : gone) g.push_back(id(n));
    return testing::firstBlocker(as, id(part), d, 2.0, 450.0, g, start);
  }
};

const Vec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);

}  // namespace

TEST_CASE("press: 23 parts, base fixed, the outer parts come off first") {
  Press p;
  CHECK(p.as.parts.size() == 23);
  CHECK(p.as.parts[p.id("base")].fixed);
  CHECK(p.blocker("handle_hub", Z) == "");
  CHECK(p.blocker("handle_knob", X) == "");
  CHECK(p.blocker("handle_knob#2", -X) == "");
  CHECK(p.blocker("handle_arm", Y) == "");
  CHECK(p.blocker("column_bolt", -Z) == "");
  CHECK(p.blocker("column_bolt#2", -Z) == "");
  CHECK(p.blocker("handle_arm", X) == "handle_knob");
  CHECK(p.blocker("spindle", Z) == "handle_hub");
  CHECK(p.blocker("column_nut#2", Z) == "handle_arm");
  CHECK(p.blocker("spindle", Z, {"handle_hub"}) == "");
}

TEST_CASE("press: the anvil screws need a dual motion (up 30, then sideways in y)") {
  Press p;
  for (const char* s : {"anvil_screw", "anvil_screw#2", "anvil_screw#3", "anvil_screw#4"}) {
    CAPTURE(s);
    CHECK(p.blocker(s, Z) == "platen");
    CHECK(p.blocker(s, -Z) == "anvil");
    CHECK(p.blocker(s, Y) != "");
    CHECK(p.blocker(s, -Y) != "");
    CHECK(p.blocker(s, X) != "");
    CHECK(p.blocker(s, -X) != "");
    // Dual D(+z, +-y): the primary part is free up to the platen (74), the secondary free once
    // the shank is out (30) and, across the other screw, once above its head (36).
    CHECK(testing::firstBlocker(p.as, p.id(s), Z, 1.0, 73.0) == "");
    CHECK(p.blocker(s, Y, {}, Vec3(0, 0, 40)) == "");
    CHECK(p.blocker(s, -Y, {}, Vec3(0, 0, 40)) == "");
    CHECK(p.blocker(s, Y, {}, Vec3(0, 0, 20)) == "anvil");
    CHECK(p.blocker(s, X, {}, Vec3(0, 0, 40)) == "column#2");  // the column at x = +90
  }
}

TEST_CASE("press: the platen is deep inside and lifts off once its blockers are gone") {
  Press p;
  CHECK(p.blocker("platen", Z) != "");
  CHECK(p.blocker("platen", -Z) != "");
  CHECK(p.blocker("platen", X) == "column");
  const std::vector<std::string> above = {"handle_arm", "handle_arm#2", "handle_hub", "column_nut", "column_nut#2", "washer",
                                          "washer#2", "spindle_nut", "spindle", "crosshead"};
  CHECK(p.blocker("platen", Z, above) == "");
  // Each of those is needed: leaving one in place blocks the platen or a part above it.
  CHECK(p.blocker("crosshead", Z, {"handle_arm", "handle_arm#2", "handle_hub", "column_nut", "column_nut#2", "washer",
                                   "washer#2", "spindle_nut"}) == "");
  CHECK(p.blocker("crosshead", Z, {"handle_arm", "handle_arm#2", "handle_hub", "column_nut", "column_nut#2", "washer",
                                   "washer#2"}) == "spindle_nut");
  CHECK(p.blocker("platen", Z, {"handle_arm", "handle_arm#2", "handle_hub", "column_nut", "column_nut#2", "washer",
                                "washer#2", "spindle_nut", "crosshead"}) == "spindle");
  CHECK(p.blocker("anvil", Y, {"anvil_screw", "anvil_screw#2", "anvil_screw#3", "anvil_screw#4"}) == "");
}
