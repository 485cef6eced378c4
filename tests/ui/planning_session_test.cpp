// The must-show session of issue 5, in the real window under Xvfb: open the press, mark the
// platen required, the plan computes, designate an action, fuse two partitions, save the
// workspace, screenshots along the way. The screenshots are checked for content: the required
// part is red where it is drawn (and hardly anywhere else in the view), the panels are there,
// and the picture changes after the edits. Reopening the saved workspace brings every edit back
// with the cached static information (no second preprocessing).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_util.h"
#include "ui_test_util.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kPress = DISMANTLE_SOURCE_DIR "/samples/press.obj";

RunResult underXvfb(const std::string& home, const std::string& args) {
  return runShell("XDG_CONFIG_HOME=" + home + "/config XDG_CACHE_HOME=" + home +
                  "/cache timeout 300 xvfb-run -a -s '-screen 0 1400x860x24' " + dismantleBinary() +
                  " --width 1360 --height 820 " + args);
}

// Red pixels inside / outside a rectangle, counted only inside the 3D view.
struct RedCount {
  double inside = 0, outside = 0;
};
RedCount redAround(const dismantle::ui::Image& im, const json& viewport, const json& box) {
  const int vx0 = viewport[0].get<int>(), vy0 = viewport[1].get<int>();
  const int vx1 = vx0 + viewport[2].get<int>(), vy1 = vy0 + viewport[3].get<int>();
  const int bx0 = box[0].get<int>(), by0 = box[1].get<int>(), bx1 = box[2].get<int>(), by1 = box[3].get<int>();
  std::size_t in = 0, inTotal = 0, out = 0, outTotal = 0;
  for (int y = std::max(0, vy0); y < std::min(im.height, vy1); ++y)
    for (int x = std::max(0, vx0); x < std::min(im.width, vx1); ++x) {
      const auto* p = im.pixel(x, y);
      const bool red = p[0] > 120 && p[0] > 2 * p[1] && p[0] > 2 * p[2];
      const bool inBox = x >= bx0 && x <= bx1 && y >= by0 && y <= by1;
      (inBox ? inTotal : outTotal)++;
      if (red) (inBox ? in : out)++;
    }
  return {inTotal ? double(in) / double(inTotal) : 0, outTotal ? double(out) / double(outTotal) : 0};
}

bool contains(const json& list, const std::string& s) {
  for (const auto& e : list)
    if (e == s) return true;
  return false;
}

}  // namespace

TEST_CASE("scripted planning session under Xvfb: require, compute, designate, fuse, save, screenshots") {
  REQUIRE_MESSAGE(runShell("command -v xvfb-run").exitCode == 0, "xvfb-run is missing: run ./setup.sh");
  const std::string home = testOutput("planning_session");
  fs::remove_all(home);
  fs::create_directories(home);
  const std::string shotOpen = home + "/1_open.png", shotRequired = home + "/2_required.png",
                    shotEdited = home + "/3_edited.png", shotExploded = home + "/4_exploded.png";
  const std::string stateRequired = home + "/2_required.json", stateEdited = home + "/3_edited.json";
  const std::string workspace = home + "/press_workspace.json";
  const std::string script = home + "/session.txt";
  std::ofstream(script) << "autopreprocess off\n"
                        << "open " << kPress << "\n"
                        << "fix base\n"  // the press's base plate is fixed (samples/README.md)
                        << "preprocess\n"
                        << "screenshot " << shotOpen << "\n"
                        << "require platen\n"
                        << "plan solved\n"
                        << "panel plan\n"
                        << "screenshot " << shotRequired << "\n"
                        << "dump-state " << stateRequired << "\n"
                        << "designate handle_hub S(+z)\n"
                        << "fuse washer washer#2\n"
                        << "select-partition washer\n"
                        << "panel properties\n"
                        << "plan solved\n"
                        << "save " << workspace << "\n"
                        << "screenshot " << shotEdited << "\n"
                        << "dump-state " << stateEdited << "\n"
                        << "explode on\n"
                        << "screenshot " << shotExploded << "\n"
                        << "quit\n";
  const RunResult r = underXvfb(home, "--script " + script);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(r.err.find("running the workbench headless") == std::string::npos);  // a real window

  const json s2 = json::parse(readText(stateRequired)), s3 = json::parse(readText(stateEdited));
  // The plan was computed right after marking the platen required.
  REQUIRE(s2.contains("plan"));
  CHECK(s2["plan"]["solved"] == true);
  CHECK(s2["plan"]["steps"].get<int>() >= 2);
  CHECK(contains(s2["plan"]["sequence"], "platen"));
  CHECK(s2["required"] == json::array({"platen"}));
  CHECK(contains(s2["fixed"], "base"));
  CHECK(s2["up"] == "z");  // the press is Z-up: it stands upright
  for (const char* p : {"parts", "plan", "log"})
    CHECK_MESSAGE(contains(s2["panels"], p), "panel " << p << " not drawn");
  for (const char* p : {"parts", "properties", "log"})
    CHECK_MESSAGE(contains(s3["panels"], p), "panel " << p << " not drawn");
  // The edits are in the problem and were saved.
  CHECK(s3["plan"]["designated"].size() == 1);
  CHECK(s3["plan"]["designated"][0]["action"] == "S(+z)");
  REQUIRE(s3["plan"]["fused"].is_array());
  bool washersFused = false;
  for (const auto& f : s3["plan"]["fused"]) washersFused |= f == "washer, washer#2";
  CHECK(washersFused);
  CHECK(s3["modified"] == false);
  CHECK(s3["workspace"] == workspace);
  REQUIRE(fs::exists(workspace));

  // Pictures: no red before anything is required; the platen red where it is drawn; the
  // edits (arrow of the designated action, selection) change the picture.
  const auto a = loadPng(shotOpen), b = loadPng(shotRequired), c = loadPng(shotEdited);
  REQUIRE(a.width == 1360);
  REQUIRE(b.width == 1360);
  REQUIRE(c.width == 1360);
  REQUIRE(s2.contains("required_screen_box"));
  const RedCount before = redAround(a, s2["viewport"], s2["required_screen_box"]);
  const RedCount after = redAround(b, s2["viewport"], s2["required_screen_box"]);
  MESSAGE("red inside the platen's screen box: " << before.inside << " -> " << after.inside
                                                 << ", elsewhere in the view: " << after.outside);
  CHECK(before.inside < 0.01);
  CHECK(after.inside > 0.15);
  CHECK(after.outside < 0.01);
  CHECK(fractionDifferent(a, b, 20) > 0.005);
  CHECK(fractionDifferent(b, c, 20) > 0.005);
  const auto d = loadPng(shotExploded);  // the explosion preview moves the plan's parts apart
  REQUIRE(d.width == 1360);
  CHECK(fractionDifferent(c, d, 20) > 0.02);

  // Reopening the workspace restores the problem at once: static information from the cache.
  const std::string stateReopened = home + "/4_reopened.json";
  std::ofstream(script) << "open " << workspace << "\n"
                        << "plan solved\n"
                        << "dump-state " << stateReopened << "\n"
                        << "quit\n";
  const RunResult r2 = underXvfb(home, "--script " + script);
  INFO(r2.err);
  REQUIRE(r2.exitCode == 0);
  const json s4 = json::parse(readText(stateReopened));
  CHECK(s4["required"] == json::array({"platen"}));
  CHECK(s4["plan"]["designated"] == s3["plan"]["designated"]);
  CHECK(s4["plan"]["fused"] == s3["plan"]["fused"]);
  CHECK(s4["modified"] == false);
  CHECK(r2.err.find("preprocessing") == std::string::npos);
}
