// Issue 17: a required part that other parts enclose is still found on screen. `dismantle render`
// of the crate with cargo_large required (inside the closed crate, under the lid and the small
// cargo) and of rocker_cover with the rocker arm required (under the cover) shows red pixels in
// every style: the x-ray pass draws the part through whatever hides it.
#include <doctest/doctest.h>

#include <filesystem>

#include "run_util.h"
#include "ui_test_util.h"

namespace fs = std::filesystem;

namespace {

constexpr int W = 480, H = 320;

dismantle::ui::Image renderTo(const std::string& dir, const std::string& model, const std::string& name,
                              const std::string& options) {
  const std::string out = dir + "/" + name + ".png";
  const RunResult r =
      runShell("XDG_CACHE_HOME='" + dir + "/cache' " + dismantleBinary() + " render '" + model + "' -o '" + out +
               "' --width " + std::to_string(W) + " --height " + std::to_string(H) + " " + options);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const dismantle::ui::Image im = loadPng(out);
  REQUIRE(im.width == W);
  return im;
}

double redShare(const std::string& dir, const std::string& model, const std::string& name, const std::string& options) {
  return fractionRed(renderTo(dir, model, name, options), 0, 0, W, H);
}

// Pixels in the selection's cyan (look().highlight 0.25, 0.85, 1.0), which nothing else here has.
double cyanShare(const dismantle::ui::Image& im) {
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.pixel(x, y);
      n += p[2] > 150 && p[1] > 130 && p[0] < 120;
    }
  return double(n) / (double(im.width) * im.height);
}

}  // namespace

TEST_CASE("a required part enclosed by others has red pixels on screen, in every style") {
  const std::string dir = testOutput("xray_render");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string crate = DISMANTLE_SOURCE_DIR "/samples/crate.obj";
  const std::string rocker = DISMANTLE_SOURCE_DIR "/samples/rocker_cover.obj";
  for (const std::string style : {"opaque", "involved", "transparent"}) {
    CAPTURE(style);
    const double cargo =
        redShare(dir, crate, "crate_" + style, std::string("--fixed crate --require cargo_large --style ") + style);
    const double arm =
        redShare(dir, rocker, "rocker_" + style, std::string("--fixed head --require rocker_arm --style ") + style);
    MESSAGE("red share: cargo_large " << cargo << ", rocker_arm " << arm);
    CHECK(cargo > 0.01);
    CHECK(arm > 0.005);
  }
  // Nothing required, nothing red: the red comes from the required part, not from the model.
  CHECK(redShare(dir, crate, "crate_none", "--fixed crate --style opaque") < 0.0005);
}

TEST_CASE("a selected part enclosed by others shows through them in the selection colour") {
  const std::string dir = testOutput("xray_select");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string crate = DISMANTLE_SOURCE_DIR "/samples/crate.obj";
  const double selected =
      cyanShare(renderTo(dir, crate, "selected", "--fixed crate --select cargo_large --style opaque"));
  const double none = cyanShare(renderTo(dir, crate, "none", "--fixed crate --style opaque"));
  MESSAGE("cyan share: cargo_large selected " << selected << ", nothing selected " << none);
  CHECK(selected > 0.01);
  CHECK(none < 0.0005);
}
