// Real key presses (issue 5): the workbench under Xvfb gets X key events from xdotool (through
// XTEST, as a keyboard would send them), not the shortcut table, and the pressed style hotkey
// changes what is drawn. The script only waits for the key (wait-key) and records before and after.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_util.h"
#include "ui_test_util.h"

namespace fs = std::filesystem;

namespace {
// Runs DIR/drive.sh inside a fresh X server (its $1: the workbench), settings and cache in DIR.
RunResult runDriver(const std::string& dir) {
  return runShell("XDG_CONFIG_HOME=" + dir + " XDG_CACHE_HOME=" + dir +
                  "/cache timeout 240 xvfb-run -a -s '-screen 0 1280x720x24' sh " + dir + "/drive.sh " +
                  dismantleBinary());
}
}  // namespace

TEST_CASE("real key presses: T switches the style, Space, Right, Left and Escape drive the animation view") {
  REQUIRE_MESSAGE(runShell("command -v xvfb-run").exitCode == 0, "xvfb-run is missing: run ./setup.sh");
  const std::string dir = testOutput("real_keys");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string before = dir + "/before.png", after = dir + "/after.png";
  const std::string ready = dir + "/ready.json", state = dir + "/after.json";
  // Issue 14: the animation view's keys (thesis §4.2.5) as a keyboard sends them, on the crate's
  // plan (two phases at least): each dump-state tells the driver to press the next key.
  const char* animationKeys[] = {"Space", "Right", "Left", "Escape"};
  std::ofstream session(dir + "/session.txt");
  session << "autopreprocess off\n"
          << "open " DISMANTLE_TEST_DATA "/iv_vise/derived/vise.obj\n"
          << "screenshot " << before << "\n"
          << "dump-state " << ready << "\n"  // tells the driver to press
          << "wait-key T 60\n"
          << "screenshot " << after << "\n"
          << "dump-state " << state << "\n"
          << "open " DISMANTLE_SOURCE_DIR "/samples/crate.obj\n"
          << "fix crate\npreprocess\nrequire cargo_large\nplan solved\nanimation on\n"
          << "dump-state " << dir << "/animation_0.json\n";
  for (int i = 0; i < 4; ++i)
    session << "wait-key " << animationKeys[i] << " 60\n"
            << "dump-state " << dir << "/animation_" << i + 1 << ".json\n";
  session << "quit\n";
  session.close();
  // The driver, inside the X server: start the workbench, wait until its script is ready, put the
  // pointer over its window (no window manager: keyboard focus follows the pointer) and press t;
  // then each animation key once the state before it is written.
  std::ofstream drive(dir + "/drive.sh");
  drive << "\"$1\" --width 1000 --height 600 --script " << dir << "/session.txt &\n"
        << "pid=$!\n"
        << "for i in $(seq 1 600); do [ -f " << ready << " ] && break; sleep 0.1; done\n"
        << "wid=$(xdotool search --sync --name '^Dismantle' | head -1)\n"
        << "xdotool mousemove --window \"$wid\" 500 300\n"
        << "xdotool key t\n";
  const char* xKeys[] = {"space", "Right", "Left", "Escape"};
  for (int i = 0; i < 4; ++i)
    drive << "for i in $(seq 1 1200); do [ -f " << dir << "/animation_" << i << ".json ] && break; sleep 0.1; done\n"
          << "xdotool key " << xKeys[i] << "\n";
  drive << "wait $pid\n";
  drive.close();
  const RunResult r = runDriver(dir);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(r.err.find("running the workbench headless") == std::string::npos);  // a real window
  CHECK(nlohmann::json::parse(readText(ready))["style"] == "opaque");
  CHECK(nlohmann::json::parse(readText(state))["style"] == "transparent");
  const auto a = loadPng(before), b = loadPng(after);
  REQUIRE(a.width == 1000);
  REQUIRE(b.width == 1000);
  const double changed = fractionDifferent(a, b, 20);
  MESSAGE("pixels changed by the key press: " << changed);
  CHECK(changed > 0.02);

  std::vector<nlohmann::json> anim;
  for (int i = 0; i <= 4; ++i) anim.push_back(nlohmann::json::parse(readText(dir + "/animation_" + std::to_string(i) + ".json"))["animation"]);
  REQUIRE(anim[0]["on"] == true);
  REQUIRE(anim[0]["phases"].get<int>() >= 2);
  CHECK(anim[0]["phase"] == 0);
  CHECK(anim[1]["phase"] == 1);  // Space: the next preview
  CHECK(anim[1]["stage"] == "preview");
  CHECK(anim[2]["phase"] == 1);  // Right: the phase shown animates
  CHECK(anim[2]["stage"] == "animating");
  CHECK(anim[3]["phase"] == 0);  // Left: the previous preview
  CHECK(anim[3]["stage"] == "preview");
  CHECK(anim[4]["on"] == false);  // Escape: back to the planning view
}

TEST_CASE("a plain click in the view selects the part under the pointer, as in CAD tools") {
  // Issue 21, point 1: no modifier key. The driver clicks at the middle of the 3D view, which the
  // first dump-state reports (window pixels), and the script waits until a part is selected.
  REQUIRE_MESSAGE(runShell("command -v xvfb-run").exitCode == 0, "xvfb-run is missing: run ./setup.sh");
  const std::string dir = testOutput("real_click");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string ready = dir + "/ready.json", state = dir + "/after.json", shot = dir + "/selected.png";
  std::ofstream(dir + "/session.txt") << "autopreprocess off\n"
                                      << "open " DISMANTLE_TEST_DATA "/iv_vise/derived/vise.obj\n"
                                      << "frames 5\n"
                                      << "dump-state " << ready << "\n"  // tells the driver to click
                                      << "wait-selection 60\n"
                                      << "screenshot " << shot << "\n"
                                      << "dump-state " << state << "\n"
                                      << "quit\n";
  // "viewport":[x,y,w,h] in the JSON (spaces and line breaks removed first): click at its centre.
  std::ofstream(dir + "/drive.sh")
      << "\"$1\" --width 1000 --height 600 --script " << dir << "/session.txt &\n"
      << "pid=$!\n"
      << "for i in $(seq 1 600); do [ -f " << ready << " ] && break; sleep 0.1; done\n"
      << "vp=$(tr -d ' \\n' < " << ready << " | grep -o '\"viewport\":\\[[^]]*\\]' | sed 's/.*\\[//; s/\\]//')\n"
      << "x=$(echo \"$vp\" | awk -F, '{printf \"%d\", $1 + $3 / 2}')\n"
      << "y=$(echo \"$vp\" | awk -F, '{printf \"%d\", $2 + $4 / 2}')\n"
      << "wid=$(xdotool search --sync --name '^Dismantle' | head -1)\n"
      << "xdotool mousemove --window \"$wid\" \"$x\" \"$y\"\n"
      << "sleep 0.3\n"
      << "xdotool click 1\n"
      << "wait $pid\n";
  const RunResult r = runDriver(dir);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(nlohmann::json::parse(readText(ready))["selection"].empty());
  const auto after = nlohmann::json::parse(readText(state));
  REQUIRE(after["selection"].size() == 1);
  MESSAGE("selected by the click: " << after["selection"][0].get<std::string>());
}
