// Issue 14: `dismantle` with no arguments shows a plan, not an empty problem: the bundled press
// with its base fixed and the platen required, planned, in the explosion preview, a hint in the
// status bar until the first edit — and the state at open is no edit (nothing to undo, nothing
// unsaved). The app's wiring: the no-argument run's picture has the required platen's red.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "run_util.h"
#include "ui/render/gl_context.h"
#include "ui/workbench/first_run.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;
using nlohmann::json;

TEST_CASE("first run: the press opens planned, base fixed, platen required, exploded, with a hint") {
  freshCache("cache_first_run");
  auto context = createHeadlessContext(1600, 960);
  Workbench wb(*context, "");
  openPressStarter(wb);
  for (int i = 0; i < 3; ++i) wb.frame();
  const json s = json::parse(wb.stateJson());
  CHECK(s["required"] == json::array({"platen"}));
  CHECK(std::find(s["fixed"].begin(), s["fixed"].end(), "base") != s["fixed"].end());
  REQUIRE(s.contains("plan"));
  CHECK(s["plan"]["solved"] == true);
  CHECK(s["explosion"] == true);
  CHECK(s["modified"] == false);
  CHECK_FALSE(wb.canUndo());
  const std::string hint = s["status_hint"];
  MESSAGE("hint: " << hint);
  CHECK(hint.find("Press A") != std::string::npos);
  // The first edit is the user's: undoable, and the hint has done its job.
  wb.setRequired({part(wb, "handle_hub")}, true);
  CHECK(wb.canUndo());
  CHECK(json::parse(wb.stateJson())["status_hint"] == "");
}

TEST_CASE("dismantle with no arguments opens the press planned: the platen is red in its picture") {
  // The cache the test above filled: the press opens planned at once. The same model opened by
  // name is the plain open: nothing required, no red.
  const std::string cache = testOutput("cache_first_run");
  auto shoot = [&](const std::string& model, const std::string& out) {
    const RunResult r = runShell("XDG_CONFIG_HOME=" + testOutput("config_first_run") + " XDG_CACHE_HOME=" + cache +
                                 " " + dismantleBinary() + " " + model +
                                 " --headless --width 1600 --height 960 --screenshot '" + out + "'");
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    const Image shot = loadPng(out);
    REQUIRE(shot.width == 1600);
    return fractionRed(shot, 0, 0, shot.width, shot.height);
  };
  const double first = shoot("", testOutput("first_run.png"));
  const double plain = shoot(DISMANTLE_SOURCE_DIR "/samples/press.obj", testOutput("first_run_plain.png"));
  MESSAGE("red share of the window: first run " << first << ", the press opened by name " << plain);
  // The explosion stands tall (its layout holds in perspective), so the platen is small in it.
  CHECK(first > 0.0008);
  CHECK(plain < 0.0004);
}
