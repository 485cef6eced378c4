// `dismantle render --view phase:K` (SPEC §6): the animation view's preview of one phase, headless,
// on the crate with the large cargo required (lid, both small boxes, then the large one): the
// phase's partitions are red where they end, so the red moves between the phases; a phase the
// plan does not have, or a K that is not a number, is refused.
#include <doctest/doctest.h>

#include <filesystem>

#include "run_util.h"
#include "ui_test_util.h"

namespace fs = std::filesystem;

namespace {

const std::string kCrate = DISMANTLE_SOURCE_DIR "/samples/crate.obj";

RunResult render(const std::string& args) {
  return runShell("XDG_CACHE_HOME='" + testOutput("cache_render_phase") + "' " + dismantleBinary() + " render '" +
                  kCrate + "' --fixed crate --require cargo_large --width 640 --height 400 " + args);
}

struct Red {
  int count = 0;
  double y = 0;  // centroid row
};
Red redOf(const dismantle::ui::Image& im) {
  Red r;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const auto* p = im.pixel(x, y);
      if (p[0] > 170 && p[1] < 90 && p[2] < 90) ++r.count, r.y += y;
    }
  if (r.count) r.y /= r.count;
  return r;
}

}  // namespace

TEST_CASE("render --view phase:K draws the phase preview with its cues, and refuses phases the plan lacks") {
  const std::string p0 = testOutput("phase0.png"), p2 = testOutput("phase2.png"), plain = testOutput("phase_plan.png");
  for (const auto& f : {p0, p2, plain}) fs::remove(f);
  RunResult r = render("--view phase:0 -o '" + p0 + "'");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(r.err.find("visual cues of the phase's partitions: ") != std::string::npos);
  r = render("--view phase:2 -o '" + p2 + "'");
  REQUIRE(r.exitCode == 0);
  r = render("--view planning -o '" + plain + "'");
  REQUIRE(r.exitCode == 0);
  const auto a = loadPng(p0), b = loadPng(p2), c = loadPng(plain);
  REQUIRE(a.width == 640);
  REQUIRE(b.width == 640);
  const Red ra = redOf(a), rb = redOf(b), rc = redOf(c);
  MESSAGE("red pixels: phase 0 " << ra.count << " (row " << ra.y << "), phase 2 " << rb.count << " (row " << rb.y
                                 << "), planning " << rc.count << " (row " << rc.y << ")");
  CHECK(ra.count > 200);  // the lid, lifted off
  CHECK(rb.count > 200);  // the large cargo, lifted out
  CHECK(fractionDifferent(a, b, 20) > 0.02);
  CHECK(fractionDifferent(a, c, 20) > 0.02);
  // In the planning view the required cargo (red) is shut in the crate under its lid and shown
  // through them (x-ray, issue 17), below where phase 0 shows the lid red, lifted off.
  CHECK(rc.count > 200);
  CHECK(rc.y > ra.y);

  r = render("--view phase:9 -o '" + p0 + "'");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("phases 0..2") != std::string::npos);
  r = render("--view phase:x -o '" + p0 + "'");
  CHECK(r.exitCode == 2);
  CHECK(r.err.find("phase:K needs K") != std::string::npos);
}
