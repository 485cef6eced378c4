// Issue 17 in the Workbench (in process, EGL): the rocker arm, required inside its unity and
// under the cover, is red on screen in the opaque style and the Plan panel says it comes out with
// the shaft and the spacer; a stuck plan's diagnosis (what dump-state reports, in the panel's
// order) starts with the stuck partition's sentence, and the stuck cargo inside the crate is on
// screen.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "ui/render/gl_context.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {

// Opens a sample with its fixed part marked and preprocessed.
}  // namespace

TEST_CASE("workbench: the required rocker arm shows through the cover and comes out with its set") {
  freshCache("cache_inseparable_rocker");
  auto context = createHeadlessContext(900, 600);
  Workbench wb(*context, "");
  openSample(wb, "rocker_cover", "head");
  wb.setStyle(RenderStyle::Opaque);
  const Image before = settledView(wb);
  CHECK(fractionRed(before, 0, 0, before.width, before.height) < 0.0005);
  wb.setRequired({part(wb, "rocker_arm")}, true);
  const Image after = settledView(wb);
  const double red = fractionRed(after, 0, 0, after.width, after.height);
  MESSAGE("red share with the hidden arm required: " << red);
  CHECK(red > 0.003);
  const nlohmann::json state = nlohmann::json::parse(wb.stateJson());
  CHECK(state["plan"]["solved"] == true);
  REQUIRE(state["plan"]["inseparable"].size() == 1);
  CHECK(
      state["plan"]["inseparable"][0] ==
      "rocker_arm comes out together with rocker_shaft and spacer (they cannot be separated by the evaluated motions)");
}

TEST_CASE("workbench: a stuck plan's diagnosis starts with its sentence") {
  freshCache("cache_inseparable_stuck");
  auto context = createHeadlessContext(900, 600);
  Workbench wb(*context, "");
  openSample(wb, "crate", "crate");
  PlanSession& s = *wb.planSession();
  wb.setRequired({part(wb, "cargo_large")}, true);
  const int lid = s.planner().tree().leafOf(part(wb, "lid"));
  const auto down = s.planner().findAction(lid, ActionType::Singular, {Vec3(0, 0, -1)});
  REQUIRE(down);
  wb.designate(lid, Designation{*down, std::nullopt, std::nullopt});  // into the fixed crate: futile
  wb.setStyle(RenderStyle::Opaque);
  // The stuck cargo, diagnosed and shut in the crate, is on screen (red, with the orange rim).
  const Image shot = settledView(wb);
  CHECK(fractionRed(shot, 0, 0, shot.width, shot.height) > 0.003);
  const nlohmann::json state = nlohmann::json::parse(wb.stateJson());
  CHECK(state["plan"]["solved"] == false);
  const nlohmann::json& problems = state["plan"]["problems"];
  REQUIRE_FALSE(problems.empty());
  CHECK(problems[0]["reason"] == "stuck");
  const std::string lead = problems[0]["sentence"];
  MESSAGE(lead);
  CHECK(lead.rfind("cargo_large is stuck: ", 0) == 0);
  // Sliding along +x first clears the first small cargo: lid and the other small one suffice (D(+x, +z)).
  CHECK(lead.find("removing lid and cargo_small#2") != std::string::npos);
  CHECK(lead.find("would free it along D(+x, +z)") != std::string::npos);
}
