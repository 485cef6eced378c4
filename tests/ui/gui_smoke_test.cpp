// The real window under Xvfb (GLFW + GL 4.5 on Mesa): a scripted session (open, select, require,
// restyle, move a panel, screenshots, quit) runs to the end; the window shows the panels and the
// model; the layout is remembered for the next run. Xvfb is part of the toolchain (setup.sh):
// its absence is a failure, not a skip.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_util.h"
#include "ui_test_util.h"

namespace fs = std::filesystem;

namespace {

const std::string kVise = DISMANTLE_TEST_DATA "/iv_vise/derived/vise.obj";

RunResult underXvfb(const std::string& config, const std::string& args) {
  // A private static-information cache: nothing of the user's, nothing stale from other runs.
  return runShell("XDG_CONFIG_HOME=" + config + " XDG_CACHE_HOME=" + config +
                  "/cache timeout 240 xvfb-run -a -s '-screen 0 1280x720x24' " + dismantleBinary() + " " + args);
}

}  // namespace

TEST_CASE("GUI smoke test under Xvfb: scripted session, panels, picture, remembered layout") {
  REQUIRE_MESSAGE(runShell("command -v xvfb-run").exitCode == 0, "xvfb-run is missing: run ./setup.sh");
  const std::string config = testOutput("gui_config");
  fs::remove_all(config);
  const std::string before = testOutput("gui_before.png"), after = testOutput("gui_after.png");
  const std::string state = testOutput("gui_state.json");
  for (const auto& f : {before, after, state}) fs::remove(f);
  const std::string script = testOutput("gui_session.txt");
  std::ofstream(script) << "autopreprocess off\n"
                        << "open " << kVise << "\n"
                        << "screenshot " << before << "\n"
                        << "select T04__S016_Cube\n"
                        << "key R\n"     // required, by its shortcut
                        << "deselect\n"  // the selection tint would hide the red
                        << "key T\n"     // transparent style
                        << "panel display\n"
                        << "screenshot " << after << "\n"
                        << "dump-state " << state << "\n"
                        << "quit\n";
  const RunResult r = underXvfb(config, "--width 1200 --height 700 --script " + script);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(r.err.find("running the workbench headless") == std::string::npos);  // it was a real window
  const auto a = loadPng(before), b = loadPng(after);
  REQUIRE(a.width == 1200);
  REQUIRE(a.height == 700);
  REQUIRE(b.width == 1200);
  CHECK(fractionRed(a, 0, 0, a.width, a.height) < 0.001);
  CHECK(fractionRed(b, 0, 0, b.width, b.height) > 0.01);
  CHECK(fractionDifferent(a, b, 20) > 0.02);
  const auto j = nlohmann::json::parse(readText(state));
  std::vector<std::string> panels = j["panels"];
  for (const char* p : {"parts", "display", "log"})
    CHECK_MESSAGE(std::find(panels.begin(), panels.end(), p) != panels.end(), "panel " << p << " not drawn");
  CHECK(j["required"] == nlohmann::json::array({"T04__S016_Cube"}));

  // The layout (active tab "display" on the right) and the recent file were remembered.
  const std::string settings = config + "/dismantle/workbench.json";
  REQUIRE(fs::exists(settings));
  const auto saved = nlohmann::json::parse(readText(settings));
  CHECK(saved["layout"]["right"]["active"] == "display");
  CHECK(saved["recent"][0] == fs::absolute(kVise).lexically_normal().string());
  CHECK(saved["style"] == "transparent");
  const std::string state2 = testOutput("gui_state2.json");
  std::ofstream(script) << "autopreprocess off\nopen " << kVise << "\ndump-state " << state2 << "\nquit\n";
  const RunResult r2 = underXvfb(config, "--width 1200 --height 700 --script " + script);
  INFO(r2.err);
  REQUIRE(r2.exitCode == 0);
  const auto j2 = nlohmann::json::parse(readText(state2));
  panels = j2["panels"].get<std::vector<std::string>>();
  CHECK(std::find(panels.begin(), panels.end(), "display") != panels.end());
  CHECK(j2["style"] == "transparent");
}

TEST_CASE("GUI under Xvfb: --screenshot of the default sample and bad files do not crash") {
  const std::string config = testOutput("gui_config2");
  const std::string shot = testOutput("gui_sample.png");
  fs::remove(shot);
  RunResult r = underXvfb(config, "--width 1280 --height 720 --screenshot " + shot);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(pngInfo(shot).width == 1280);
  const std::string bad = testOutput("bad_model.obj");
  std::ofstream(bad) << "v 1 2\nf 1 2 3 4 5\nthis is not obj\n";
  r = underXvfb(config, bad + " --screenshot " + testOutput("never2.png"));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("bad_model.obj") != std::string::npos);
}
