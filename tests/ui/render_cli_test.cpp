// `dismantle render` end to end through the binary, headless (SPEC §6): the explosion view with
// its motion blur and guidelines, workspaces and static-information files as input, the ground,
// the contact graph, an unsolved plan, and bad input. Each test has its own static-information
// cache, so the first render of the crate preprocesses it in process.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_util.h"
#include "ui_test_util.h"

namespace fs = std::filesystem;
using dismantle::ui::Image;

namespace {

const std::string kCrate = DISMANTLE_SOURCE_DIR "/samples/crate.obj";
constexpr int W = 640, H = 400;

struct Renders {
  std::string dir;
  explicit Renders(const std::string& name) : dir(testOutput(name)) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  std::string file(const std::string& name) const { return dir + "/" + name; }
  RunResult run(const std::string& args) const {
    return runShell("XDG_CACHE_HOME='" + dir + "/cache' " + dismantleBinary() + " " + args);
  }
  // Renders FILE with the options into NAME.png; the image (empty on failure, reported).
  Image render(const std::string& file, const std::string& name, const std::string& options) const {
    const std::string out = this->file(name + ".png");
    const RunResult r = run("render '" + file + "' -o '" + out + "' --width " + std::to_string(W) + " --height " +
                            std::to_string(H) + " " + options);
    INFO(r.err);
    CHECK(r.exitCode == 0);
    return loadPng(out);
  }
};

struct RedSpot {
  double fraction = 0, x = 0, y = 0;  // share of the image, centroid
};
RedSpot red(const Image& im) {
  RedSpot s;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.pixel(x, y);
      if (p[0] > 120 && p[0] > 2 * p[1] && p[0] > 2 * p[2]) s.fraction += 1, s.x += x, s.y += y;
    }
  if (s.fraction > 0) s.x /= s.fraction, s.y /= s.fraction;
  s.fraction /= double(im.width) * im.height;
  return s;
}

const std::string kCrateProblem = "--fixed crate --require cargo_large";

}  // namespace

TEST_CASE("render --view explosion: the required part leaves the crate, blurred by default, guidelines drawn") {
  Renders r("render_explosion");
  // See-through, so the cargo shows inside the closed crate (required parts stay opaque red).
  const Image planning = r.render(kCrate, "planning", kCrateProblem + " --style transparent");
  const Image blurred = r.render(kCrate, "explosion", kCrateProblem + " --view explosion");
  const Image sharp = r.render(kCrate, "explosion_sharp", kCrateProblem + " --view explosion --blur 0 --style transparent");
  const Image longTrail = r.render(kCrate, "explosion_p09", kCrateProblem + " --view explosion --persistence 0.9");
  REQUIRE(planning.width == W);
  REQUIRE(blurred.width == W);
  REQUIRE(sharp.width == W);
  REQUIRE(longTrail.width == W);
  const RedSpot home = red(planning), lifted = red(sharp);
  MESSAGE("red: planning " << home.fraction << " at y " << home.y << ", explosion " << lifted.fraction << " at y "
                           << lifted.y);
  // Lifted out of the crate (the camera frames the explosion, which is taller, so the cargo is
  // smaller on screen): the lowest red row is well above the bottom of the crate, the lowest row
  // that differs from the background (its colour at the left edge, where nothing is drawn).
  CHECK(home.fraction > 0.005);
  CHECK(lifted.fraction > 0.1 * home.fraction);  // a seventh since the layout holds in perspective
  int redBottom = -1, drawnBottom = -1;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::uint8_t *p = sharp.pixel(x, y), *bg = sharp.pixel(0, y);
      if (p[0] > 120 && p[0] > 2 * p[1] && p[0] > 2 * p[2]) redBottom = y;
      if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 30) drawnBottom = y;
    }
  MESSAGE("explosion: lowest red row " << redBottom << ", lowest drawn row " << drawnBottom);
  CHECK(redBottom >= 0);
  CHECK(redBottom < drawnBottom - 0.2 * H);
  CHECK(fractionDifferent(planning, sharp, 20) > 0.05);
  // Ghosts: the blurred one differs from the sharp one along the path, more so with a longer trail.
  const double ghosts = fractionDifferent(sharp, blurred, 12), trail = fractionDifferent(sharp, longTrail, 12);
  MESSAGE("differ from sharp: default blur " << ghosts << ", persistence 0.9 " << trail);
  CHECK(ghosts > 0.01);
  CHECK(trail > ghosts);
  CHECK(fractionDifferent(blurred, longTrail, 12) > 0.01);
  // Guidelines: light, cool, thin pixels under the lifted parts, where the sharp view would show
  // only the crate's dark inside and the background (their colour is 0.78, 0.84, 0.92); opaque
// style, so nothing else in the picture is that light and blue.
  const Image sharpOpaque = r.render(kCrate, "explosion_sharp_opaque", kCrateProblem + " --view explosion --blur 0");
  REQUIRE(sharpOpaque.width == W);
  int light = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::uint8_t* p = sharpOpaque.pixel(x, y);
      light += p[2] > 170 && p[2] >= p[0] && p[1] > 150 && p[0] > 140;
    }
  MESSAGE("guideline-coloured pixels: " << light);
  CHECK(light > 25);
}

TEST_CASE("render takes static information and workspaces: the workspace's required parts come back") {
  Renders r("render_inputs");
  const std::string dsi = r.file("crate.dsi"), ws = r.file("crate_ws.json");
  RunResult pre = r.run("preprocess '" + kCrate + "' -o '" + dsi + "' --fixed crate");
  REQUIRE_MESSAGE(pre.exitCode == 0, pre.err);
  pre = r.run("plan '" + dsi + "' --require cargo_large --workspace '" + ws + "'");
  REQUIRE_MESSAGE(pre.exitCode == 0, pre.err);
  const Image fromInfo = r.render(dsi, "from_info", "--require cargo_large --view explosion --blur 0");
  const Image fromWs = r.render(ws, "from_workspace", "--view explosion --blur 0");
  const Image fromModel = r.render(kCrate, "from_model", kCrateProblem + " --view explosion --blur 0");
  REQUIRE(fromWs.width == W);
  CHECK(red(fromWs).fraction > 0.01);  // cargo_large, required in the workspace
  CHECK(fractionDifferent(fromInfo, fromWs, 8) < 0.001);
  CHECK(fractionDifferent(fromModel, fromWs, 8) < 0.001);
  const Image planningWs = r.render(ws, "workspace_planning", "--style transparent");
  CHECK(red(planningWs).fraction > 0.003);
  // The workspace's view settings: its rendering style is the default (here: involved).
  nlohmann::json wsJson = nlohmann::json::parse(readText(ws));
  wsJson["view"] = {{"style", "involved"}};
  const std::string wsInvolved = r.file("crate_involved.json");
  std::ofstream(wsInvolved) << wsJson.dump();
  const Image involvedSaved = r.render(wsInvolved, "workspace_involved", "");
  const Image involvedAsked = r.render(ws, "workspace_style_involved", "--style involved");
  CHECK(fractionDifferent(involvedSaved, involvedAsked, 8) < 0.001);
  CHECK(fractionDifferent(involvedSaved, r.render(ws, "workspace_opaque", "--style opaque"), 20) > 0.02);
  // A designation in the workspace is replayed: the lid slides off along +x instead of rising,
  // so the explosion is wider than it is tall.
  const std::string wsSideways = r.file("crate_lid_x.json");
  pre = r.run("plan '" + dsi + "' --require cargo_large --designate 'lid=S(+x)' --workspace '" + wsSideways + "'");
  REQUIRE_MESSAGE(pre.exitCode == 0, pre.err);
  const Image sideways = r.render(wsSideways, "from_workspace_lid_x", "--view explosion --blur 0 --camera front");
  const Image upwards = r.render(ws, "from_workspace_front", "--view explosion --blur 0 --camera front");
  CHECK(fractionDifferent(sideways, upwards, 20) > 0.05);
  auto extent = [](const Image& im) {  // width / height of what differs from the background
    int x0 = im.width, x1 = -1, y0 = im.height, y1 = -1;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x) {
        const std::uint8_t *p = im.pixel(x, y), *bg = im.pixel(0, y);  // a vertical gradient
        if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 40)
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
    return double(x1 - x0 + 1) / double(y1 - y0 + 1);
  };
  MESSAGE("aspect of the drawn explosion: lid along +x " << extent(sideways) << ", lid up " << extent(upwards));
  CHECK(extent(sideways) > extent(upwards) * 1.2);
}

TEST_CASE("render --ground draws under the model, --contacts draws the contact graph") {
  Renders r("render_overlays");
  const Image plain = r.render(kCrate, "plain", "--camera front");
  const Image ground = r.render(kCrate, "ground", "--camera front --ground");
  REQUIRE(ground.width == W);
  // Front view: the grid lies under the crate, in the lower part of the picture; the upper
  // part (sky above the crate) is untouched.
  auto rows = [](const Image& im, int y0, int y1) {
    Image out;
    out.width = im.width, out.height = y1 - y0;
    out.rgba.assign(im.rgba.begin() + std::ptrdiff_t(y0) * im.width * 4, im.rgba.begin() + std::ptrdiff_t(y1) * im.width * 4);
    return out;
  };
  const double below = fractionDifferent(rows(plain, H * 3 / 4, H), rows(ground, H * 3 / 4, H), 4);
  const double above = fractionDifferent(rows(plain, 0, H / 8), rows(ground, 0, H / 8), 4);
  MESSAGE("ground changes " << below << " of the bottom quarter, " << above << " of the top eighth");
  CHECK(below > 0.02);
  CHECK(above < 0.001);
  const Image contacts = r.render(kCrate, "contacts", "--contacts --fixed crate --style transparent");
  const Image noContacts = r.render(kCrate, "no_contacts", "--fixed crate --style transparent");
  // Tubes and nodes in the graph's amber, seen through the see-through parts.
  int yellow = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::uint8_t *p = contacts.pixel(x, y), *q = noContacts.pixel(x, y);
      yellow += p[0] > 150 && p[0] > p[1] && p[1] > p[2] + 30 && p[0] > q[0] + 30;
    }
  MESSAGE("contact-graph pixels: " << yellow);
  CHECK(yellow > 100);
  CHECK(fractionDifferent(contacts, noContacts, 20) > 0.002);
}

TEST_CASE("render draws an unsolved plan and says so, and bad files and options get clear errors") {
  Renders r("render_errors");
  const std::string out = r.file("out.png");
  // The lid fixed: the cargo cannot come out, but the view is still drawn.
  RunResult res = r.run("render '" + kCrate + "' --fixed crate --fixed lid --require cargo_large --view explosion -o '" + out + "'");
  CHECK(res.exitCode == 0);
  CHECK(res.err.find("not solved") != std::string::npos);
  CHECK(pngInfo(out).ok);
  fs::remove(out);
  const std::string brokenWs = r.file("broken_ws.json");
  writeFileForTest(brokenWs, "{\"format\": \"dismantle-workspace\", \"version\": 2, \"model\": ");
  res = r.run("render '" + brokenWs + "' -o '" + out + "'");
  CHECK(res.exitCode == 1);
  CHECK(res.err.find("broken_ws.json") != std::string::npos);
  const std::string brokenInfo = r.file("broken.dsi");
  RunResult pre = r.run("preprocess '" + kCrate + "' -o '" + brokenInfo + "'");
  REQUIRE(pre.exitCode == 0);
  fs::resize_file(brokenInfo, fs::file_size(brokenInfo) / 2);
  res = r.run("render '" + brokenInfo + "' -o '" + out + "'");
  CHECK(res.exitCode == 1);
  CHECK(res.err.find("broken.dsi") != std::string::npos);
  res = r.run("render '" + kCrate + "' --view phase:two -o '" + out + "'");  // phase:K itself: render_phase_test.cpp
  CHECK(res.exitCode == 2);
  CHECK(res.err.find("--view phase:K needs K") != std::string::npos);
  res = r.run("render '" + kCrate + "' --view explosion --blur 99 -o '" + out + "'");
  CHECK(res.exitCode == 2);
  CHECK(res.err.find("--blur N needs N in 0..64") != std::string::npos);
  res = r.run("render '" + kCrate + "' --view explosion --persistence 1.5 -o '" + out + "'");
  CHECK(res.exitCode == 2);
  res = r.run("render '" + kCrate + "' --view explosion --require no_such_part -o '" + out + "'");
  CHECK(res.exitCode == 1);
  CHECK(res.err.find("no_such_part") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("render --labels through the binary: the step balloons are in the PNG, in the planning view too") {
  Renders r("render_labels_cli");
  const Image plain = r.render(kCrate, "explosion", kCrateProblem + " --view explosion");
  const Image labelled = r.render(kCrate, "explosion_labels", kCrateProblem + " --view explosion --labels");
  const Image planning = r.render(kCrate, "planning", kCrateProblem);
  const Image planningLabelled = r.render(kCrate, "planning_labels", kCrateProblem + " --labels");
  REQUIRE(labelled.width == W);
  REQUIRE(planningLabelled.width == W);
  const double exploded = fractionDifferent(plain, labelled, 30), unexploded = fractionDifferent(planning, planningLabelled, 30);
  MESSAGE("share of pixels the balloons change: explosion " << exploded << ", planning " << unexploded);
  CHECK(exploded > 0.01);  // four balloons of about 120 × 20 pixels and their leaders
  CHECK(unexploded > 0.01);
}
