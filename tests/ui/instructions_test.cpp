// `dismantle instructions` (issue 13, SPEC §6): the plan as pages — index.html, instructions.json
// in SPEC's shape, an overview and one PNG per phase; the words say where each partition goes;
// a real browser (headless Chromium) shows the page with every picture loaded.
#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "run_util.h"
#include "ui/render/gl_context.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

namespace fs = std::filesystem;

namespace {

const std::string kPress = DISMANTLE_SOURCE_DIR "/samples/press.obj";

RunResult instructions(const std::string& model, const std::string& args, const std::string& cache = "cache_instructions") {
  return runShell("XDG_CACHE_HOME='" + testOutput(cache) + "' " + dismantleBinary() +
                  " instructions '" + model + "' " + args);
}

// Runs of at least `minRows` rows whose pixel in column x is dark (a rendered view's background
// is dark grey; the page is white, a picture that failed to load is white with a thin border).
int darkBands(const dismantle::ui::Image& im, int x, int minRows) {
  int bands = 0, run = 0;
  for (int y = 0; y < im.height; ++y) {
    const auto* p = im.pixel(x, y);
    const bool dark = p[0] < 110 && p[1] < 110 && p[2] < 120;
    run = dark ? run + 1 : 0;
    if (run == minRows) ++bands;
  }
  return bands;
}

}  // namespace

TEST_CASE("instructions for the press: one page, one picture per phase, every step in words") {
  const std::string dir = testOutput("instructions_press");
  fs::remove_all(dir);
  const RunResult r = instructions(kPress, "--fixed base --require platen --width 640 --height 420 -o '" + dir + "'");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(readText(dir + "/instructions.json"));
  CHECK(j["solved"] == true);
  CHECK(j["required"] == nlohmann::json::array({"platen"}));
  REQUIRE(j["phases"].size() >= 2);
  const PngInfo overview = pngInfo(dir + "/" + j["overview"].get<std::string>());
  CHECK(overview.ok);
  CHECK(overview.width == 640);
  std::set<int> steps;
  std::set<std::string> moved;
  std::vector<std::string> notes;
  CHECK(j["tolerance"].get<double>() > 0);
  for (const auto& ph : j["phases"]) {
    const PngInfo png = pngInfo(dir + "/" + ph["image"].get<std::string>());
    CHECK(png.ok);
    CHECK(png.height == 420);
    REQUIRE(!ph["steps"].empty());
    CHECK(ph["labels"].size() == ph["steps"].size());  // every moved partition named on its picture
    for (const auto& l : ph["labels"]) {
      CHECK(l["x"].get<double>() >= 0);
      CHECK(l["x"].get<double>() <= 640);
    }
    for (const auto& st : ph["steps"]) {
      steps.insert(st["step"].get<int>());
      const std::string text = st["text"];
      const std::string first = st["parts"][0];
      CHECK(text.find(first) != std::string::npos);
      // The action in words: where the partition goes.
      CHECK((text.find("out upwards (+z)") != std::string::npos || text.find("then take it out along") != std::string::npos ||
             text.find("out along") != std::string::npos));
      CHECK(st["action"].contains("type"));
      // Interference with the original meshes (SPEC §3.2): every step of the planned path is
      // within the tolerance; one that touches deeper than 0 says so in words.
      CHECK(st["interference"].get<double>() >= 0);
      CHECK(st["within_tolerance"] == true);
      CHECK(st.contains("note") == (st["interference"].get<double>() > 0));
      if (st.contains("note")) notes.push_back(st["note"]);
      for (const auto& p : st["parts"]) moved.insert(p.get<std::string>());
    }
  }
  CHECK(moved.count("platen") == 1);
  CHECK(*steps.begin() == 1);
  CHECK(int(steps.size()) == *steps.rbegin());  // 1..N, each once
  CHECK(j["overview_labels"].size() == steps.size());
  // The column nuts go up off their studs and then sideways: two legs in words.
  bool twoLegs = false;
  for (const auto& ph : j["phases"])
    for (const auto& st : ph["steps"])
      twoLegs |= st["text"].get<std::string>().find("model units, then take it out along") != std::string::npos;
  CHECK(twoLegs);
  const std::string html = readText(dir + "/index.html");
  CHECK(html.find("<img src=\"overview.png\"") != std::string::npos);
  CHECK(html.find("platen") != std::string::npos);
  for (const auto& ph : j["phases"]) CHECK(html.find(ph["image"].get<std::string>()) != std::string::npos);
  for (const std::string& n : notes) CHECK(html.find(n) != std::string::npos);
}

TEST_CASE("instructions refuse an unknown part and a missing folder, and say an unsolved plan on the page") {
  const std::string dir = testOutput("instructions_bad");
  fs::remove_all(dir);
  RunResult r = instructions(kPress, "--require no_such_part -o '" + dir + "'");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("no part named 'no_such_part'") != std::string::npos);
  CHECK(r.err.find("press.obj") != std::string::npos);
  CHECK_FALSE(fs::exists(dir + "/index.html"));
  r = instructions(kPress, "--require platen");
  CHECK(r.exitCode == 2);
  CHECK(r.err.find("-o DIR") != std::string::npos);
  // The platen with the crosshead fixed cannot come out: pages are written with the diagnosis.
  // First cache information made with the base alone fixed: the crosshead, fixed only on the
  // command line, must then be fixed in the planner (it once was not, and the plan removed it).
  fs::remove_all(testOutput("cache_instructions_fixed"));
  r = instructions(kPress, "--fixed base --require platen --width 320 --height 240 -o '" + dir + "_base'",
                   "cache_instructions_fixed");
  REQUIRE(r.exitCode == 0);
  r = instructions(kPress, "--fixed base --fixed crosshead --require platen --width 320 --height 240 -o '" + dir + "'",
                   "cache_instructions_fixed");
  INFO(r.err);
  CHECK(r.exitCode == 3);
  const auto j = nlohmann::json::parse(readText(dir + "/instructions.json"));
  CHECK(j["solved"] == false);
  REQUIRE(!j["problems"].empty());
  CHECK(readText(dir + "/index.html").find("The plan is not complete") != std::string::npos);
}

TEST_CASE("the instructions page shows every picture in headless Chromium") {
  const RunResult which = runShell("command -v chromium || command -v chromium-browser");
  if (which.exitCode != 0) {
    MESSAGE("SKIPPED: chromium is not installed (./setup.sh installs it); the page was not opened in a browser");
    WARN_MESSAGE(false, "chromium missing");
    return;
  }
  const std::string dir = testOutput("instructions_browser");
  fs::remove_all(dir);
  const RunResult r = instructions(kPress, "--fixed base --require platen --width 640 --height 420 -o '" + dir + "'");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(readText(dir + "/instructions.json"));
  const int pictures = 1 + int(j["phases"].size());
  const std::string shot = dir + "/browser.png";
  std::string browser = which.out;
  while (!browser.empty() && (browser.back() == '\n' || browser.back() == '\r')) browser.pop_back();
  // Tall enough for every picture; the virtual time budget lets the images load first.
  const int height = pictures * 700 + 400;
  const RunResult b = runShell("HOME='" + dir + "' timeout 120 '" + browser +
                               "' --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --hide-scrollbars --virtual-time-budget=5000 "
                               "--window-size=900," + std::to_string(height) + " --screenshot='" + shot + "' 'file://" +
                               dir + "/index.html'");
  INFO(b.err);
  REQUIRE(b.exitCode == 0);
  const auto im = loadPng(shot);
  REQUIRE(im.width == 900);
  // Each picture is a band of dark rows (420 px tall) near its right edge, where the background is.
  const int bands = darkBands(im, 625, 300);  // right of the close-up insets, left of the image edge
  MESSAGE("pictures on the page: " << bands << " of " << pictures);
  CHECK(bands == pictures);
}

TEST_CASE("File > Export Instructions writes the pages of the problem as it stands in the workbench") {
  freshCache("cache_export_instructions");
  setenv("DISMANTLE_BINARY", dismantleBinary().c_str(), 1);  // this test process is no dismantle
  auto context = dismantle::ui::createHeadlessContext(640, 480);
  dismantle::ui::Workbench wb(*context, "");
  openSample(wb, "crate", "crate");  // small: the sanitizer pass of CI runs this too
  wb.setRequired({part(wb, "cargo_large")}, true);
  frameUntilIdle(wb);
  const std::string dir = testOutput("export_instructions");
  fs::remove_all(dir);
  wb.exportInstructions(dir);
  CHECK(wb.busy());  // in the background
  frameUntilIdle(wb, 240);
  CHECK(logged(wb, "instructions: dismantle: wrote"));
  const auto j = nlohmann::json::parse(readText(dir + "/instructions.json"));
  CHECK(j["solved"] == true);
  CHECK(j["required"] == nlohmann::json::array({"cargo_large"}));
  CHECK(fs::exists(dir + "/index.html"));
  CHECK(fs::exists(dir + "/workspace.json"));  // the problem the pages show, reopenable
}
