// The animation view driven by a script (`dismantle --headless --script`), on the crate (Fig. 2.7)
// with the large cargo required: seen from the front, the small cargo inside the crate is hidden
// by its walls, so at the start of its phase it gets the ring only (no close-up: it is not small
// on screen), and once it is lifted out in the preview, no cue at all. A phase the plan does not
// have is an error naming the line.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_util.h"
#include "ui_test_util.h"

using nlohmann::json;

namespace {

const std::string kCrate = DISMANTLE_SOURCE_DIR "/samples/crate.obj";

RunResult runScript(const std::string& name, const std::string& text) {
  const std::string script = testOutput(name);
  std::ofstream(script) << text;
  return runShell("XDG_CONFIG_HOME=" + testOutput("config_animation") +
                  " XDG_CACHE_HOME=" + testOutput("cache_animation_script") + " " + dismantleBinary() +
                  " --headless --width 1200 --height 760 --script '" + script + "'");
}

std::string prelude() {
  return "autopreprocess off\nopen " + kCrate + "\nfix crate\npreprocess\nrequire cargo_large\nplan solved\n";
}

// Ring red (r high, g and b low) on the circle, as a fraction of its points inside the image.
double ringCoverage(const dismantle::ui::Image& im, double cx, double cy, double r) {
  int red = 0, n = 0;
  for (int k = 0; k < 360; ++k) {
    const int x = int(std::lround(cx + r * std::cos(k * 3.14159265 / 180)));
    const int y = int(std::lround(cy + r * std::sin(k * 3.14159265 / 180)));
    if (x < 0 || y < 0 || x >= im.width || y >= im.height) continue;
    const auto* p = im.pixel(x, y);
    ++n;
    red += p[0] > 170 && p[1] < 90 && p[2] < 90;
  }
  return n ? double(red) / n : 0;
}

}  // namespace

TEST_CASE("script: an occluded actor gets the ring only, a lifted one no cue (crate, front view)") {
  const std::string start = testOutput("anim_crate_start.json"), preview = testOutput("anim_crate_preview.json");
  const std::string shot = testOutput("anim_crate_start.png");
  std::filesystem::remove(start);
  const RunResult r = runScript("anim_crate.txt", prelude() +
                                                      "animation on\n"
                                                      "phase 1\n"
                                                      "view front\n"
                                                      "animate-step 0\n"
                                                      "screenshot-view " +
                                                      shot +
                                                      "\n"
                                                      "dump-state " +
                                                      start +
                                                      "\n"
                                                      "phase 1\n"
                                                      "dump-state " +
                                                      preview +
                                                      "\n"
                                                      "animation off\n"
                                                      "quit\n");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const json s = json::parse(readText(start))["animation"], p = json::parse(readText(preview))["animation"];
  CHECK(s["on"] == true);
  CHECK(s["phase"] == 1);
  CHECK(s["stage"] == "animating");
  CHECK(s["held"] == true);
  CHECK(s["time"] == 0);
  REQUIRE(s["actors"].size() == 2);  // the two small cargo boxes
  const auto im = loadPng(shot);
  REQUIRE(im.width > 0);
  for (const auto& a : s["actors"]) {
    CHECK(a["parts"][0].get<std::string>().starts_with("cargo_small"));
    CHECK(a["occluded"] == true);
    CHECK(a["cue"] == "ring");
    CHECK(a["inset"] == false);
    // The ring is drawn around it, over the crate's wall that hides it.
    CHECK(ringCoverage(im, a["ring_centre"][0].get<double>() - s["view"][0].get<double>(),
                       a["ring_centre"][1].get<double>() - s["view"][1].get<double>(), a["ring_radius"]) > 0.6);
  }
  CHECK(p["stage"] == "preview");
  for (const auto& a : p["actors"]) {
    CHECK(a["occluded"] == false);
    CHECK(a["cue"] == "none");
    CHECK(a["offset"][2].get<double>() > 0);  // lifted out along +z
  }
}

TEST_CASE("script: animation commands refuse what cannot be, naming the line") {
  RunResult r = runScript("anim_bad_phase.txt", prelude() + "animation on\nphase 9\nquit\n");
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("line 8") != std::string::npos);
  CHECK(r.err.find("phases 0..") != std::string::npos);
  r = runScript("anim_off.txt", prelude() + "animate\nquit\n");
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("the animation view is off") != std::string::npos);
  r = runShell(dismantleBinary() + " --help-script");
  for (const char* c : {"animation on|off", "phase K", "next", "animate ", "animate-step"})
    CHECK_MESSAGE(r.out.find(c) != std::string::npos, c << " is not in --help-script");
}
