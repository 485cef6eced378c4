// samples/README.md's expected plans, with the default parameters (CPU reference), and every step
// of each within the tolerance on the original meshes (SPEC §3.2).
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <set>

#include "engine/plan/interference.h"
#include "engine/plan/planner.h"
#include "sample_prep_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

const Vec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);

struct Planned {
  std::vector<std::string> order;  // part names of each step, '+'-joined, in removal order
  std::vector<ChosenAction> actions;
  bool solved = false;
};

// Plans `required` on the sample and checks every step's interference is within τ.
Planned plan(const std::string& sample, const std::vector<std::string>& required,
             const std::map<std::string, Vec3>& designations = {}) {
  const PreparedSample& s = preparedSample(sample);
  Planner p(s.as, s.info);
  for (const std::string& n : required) p.setRequired(*p.partitionByPartName(n), true);
  for (const auto& [n, d] : designations) {
    const int x = *p.partitionByPartName(n);
    p.designate(x, Designation{*p.findAction(x, ActionType::Singular, {d}), std::nullopt, std::nullopt});
  }
  const PlanResult& r = p.plan();
  Planned out;
  out.solved = r.solved;
  const InterferenceMeter meter(s.as, s.info);
  const auto steps = meter.measurePlan(r, p.tree());
  for (std::size_t i = 0; i < r.sequence.size(); ++i) {
    std::string names;
    for (int q : p.tree().node(r.sequence[i].partition).parts) names += (names.empty() ? "" : "+") + s.as.parts[q].name;
    out.order.push_back(names);
    out.actions.push_back(r.sequence[i].action);
    CHECK_MESSAGE(steps[i].depth <= meter.tolerance(), sample << " step " << names << ": " << interferenceText(steps[i], s.as));
  }
  return out;
}

int at(const Planned& p, const std::string& name) {
  const auto it = std::find(p.order.begin(), p.order.end(), name);
  REQUIRE_MESSAGE(it != p.order.end(), name << " is not a step");
  return static_cast<int>(it - p.order.begin());
}

bool along(const ChosenAction& a, const Vec3& d) { return a.type == ActionType::Singular && a.dir.isApprox(d, 1e-9); }

}  // namespace

TEST_CASE("press: the chain above the platen in the README's order, then the platen along +z") {
  const Planned p = plan("press", {"platen"});
  REQUIRE(p.solved);
  REQUIRE(p.order.size() == 11);
  CHECK(p.order.back() == "platen");
  CHECK(along(p.actions.back(), Z));
  CHECK(at(p, "handle_hub") < at(p, "spindle"));
  for (const char* x : {"handle_hub", "handle_arm", "handle_arm#2"}) CHECK(at(p, x) < at(p, "spindle_nut"));
  for (const char* x : {"spindle_nut", "column_nut", "column_nut#2", "washer", "washer#2"})
    CHECK(at(p, x) < at(p, "crosshead"));
  CHECK(at(p, "spindle") < at(p, "platen"));  // the crosshead may slide up the spindle first
  CHECK(along(p.actions[at(p, "crosshead")], Z));
  // The columns stay (their r15 shoulders are under the crosshead's r10 holes), and so do their bolts.
  for (const std::string& n : p.order) {
    const bool columnOrBolt = n.rfind("column", 0) == 0 && n.rfind("column_nut", 0) != 0;
    CHECK_MESSAGE(!columnOrBolt, n);
  }
}

TEST_CASE("crate: lid, both small cargo, then the large cargo") {
  const Planned p = plan("crate", {"cargo_large"});
  REQUIRE(p.solved);
  REQUIRE(p.order.size() == 4);
  CHECK(p.order[0] == "lid");
  CHECK(std::set<std::string>{p.order[1], p.order[2]} == std::set<std::string>{"cargo_small", "cargo_small#2"});
  CHECK(p.order[3] == "cargo_large");
  CHECK(along(p.actions[3], Z));
}

TEST_CASE("separator_stacks: left_4, left_3, left_2, left_1, all +z") {
  const Planned p = plan("separator_stacks", {"left_1"});
  REQUIRE(p.solved);
  CHECK(p.order == std::vector<std::string>{"left_4", "left_3", "left_2", "left_1"});
  for (const ChosenAction& a : p.actions) CHECK(along(a, Z));
}

TEST_CASE("heavy_part: D then E (+z), and with E designated -x: A, B, C, then E") {
  const Planned shortest = plan("heavy_part", {"E"});
  REQUIRE(shortest.solved);
  CHECK(shortest.order == std::vector<std::string>{"D", "E"});
  for (const ChosenAction& a : shortest.actions) CHECK(along(a, Z));
  const Planned sideways = plan("heavy_part", {"E"}, {{"E", -X}});
  REQUIRE(sideways.solved);
  REQUIRE(sideways.order.size() == 4);
  CHECK(std::set<std::string>(sideways.order.begin(), sideways.order.begin() + 3) == std::set<std::string>{"A", "B", "C"});
  CHECK(sideways.order.back() == "E");
  CHECK(along(sideways.actions.back(), -X));
}

TEST_CASE("dual_bolts: the bolts by dual motions D(+z, ±y), then A") {
  // A slides out along y under the roof once the bolts are gone (the nuts hang under its plate).
  const Planned p = plan("dual_bolts", {"A"});
  REQUIRE(p.solved);
  for (const char* f : {"bolt", "bolt#2"}) {
    CAPTURE(f);
    const ChosenAction& a = p.actions[at(p, f)];
    CHECK(a.type == ActionType::Dual);
    CHECK(a.primary.isApprox(Z));
    CHECK(std::abs(a.secondary.y()) == doctest::Approx(1.0));
  }
  CHECK(p.order.back() == "A");
}

TEST_CASE("wheel: per unit the axle along its tangent, then the roller") {
  std::vector<std::string> rollers;
  for (int k = 1; k <= 8; ++k) rollers.push_back("roller_" + std::to_string(k));
  const Planned p = plan("wheel", rollers);
  REQUIRE(p.solved);
  CHECK(p.order.size() == 16);
  for (int k = 1; k <= 8; ++k) {
    const std::string axle = "axle_" + std::to_string(k), roller = "roller_" + std::to_string(k);
    CHECK(at(p, axle) < at(p, roller));
    CHECK(std::abs(p.actions[at(p, axle)].dir.z()) < 1e-9);  // the tangent lies in the wheel plane
  }
}

TEST_CASE("threaded_bolt: the nut leaves along +z (or the bolt along -z)") {
  const Planned p = plan("threaded_bolt", {"nut"});
  REQUIRE(p.solved);
  REQUIRE(!p.order.empty());
  if (p.order.back() == "nut") CHECK(along(p.actions.back(), Z));
  else CHECK((p.order.front() == "bolt" && along(p.actions.front(), -Z)));
}

TEST_CASE("block grids: any required cube in one step") {
  for (const char* sample : {"blocks_3x2x2", "blocks_3x3x2"}) {
    const PreparedSample& s = preparedSample(sample);
    for (const Part& part : s.as.parts) {
      const Planned p = plan(sample, {part.name});
      CHECK_MESSAGE(p.solved, sample << " " << part.name);
      CHECK_MESSAGE(p.order.size() == 1, sample << " " << part.name);
    }
  }
}

TEST_CASE("synthetic_engine: head bolts (+z), then the head (+z), before the piston") {
  const Planned p = plan("synthetic_engine", {"piston_1"});
  REQUIRE(p.solved);
  CHECK(p.order.back() == "piston_1");
  for (int b = 1; b <= 4; ++b) {
    CHECK(at(p, "head_bolt_1_" + std::to_string(b)) < at(p, "head_1"));
    CHECK(along(p.actions[at(p, "head_bolt_1_" + std::to_string(b))], Z));
  }
  CHECK(along(p.actions[at(p, "head_1")], Z));
  // Only unit 1 is involved.
  for (const std::string& n : p.order)
    CHECK_MESSAGE((n.ends_with("_1") || n.find("_1_") != std::string::npos), n);
}
