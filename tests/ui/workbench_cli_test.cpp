// End to end through the real binary, headless: `render`, `--screenshot`, `--script`, the
// no-display fallback, and bad input (clear message, non-zero exit, no crash, no hang).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_util.h"
#include "ui_test_util.h"

namespace fs = std::filesystem;

namespace {

const std::string kVise = DISMANTLE_TEST_DATA "/iv_vise/derived/vise.obj";

std::string writeScript(const std::string& name, const std::string& text) {
  const std::string path = testOutput(name);
  std::ofstream(path) << text;
  return path;
}

// Settings go to a private folder so tests never read or write the user's.
std::string isolated() { return "XDG_CONFIG_HOME=" + testOutput("config") + " "; }

}  // namespace

TEST_CASE("render writes a PNG of the requested size with the required part red") {
  const std::string out = testOutput("render_vise.png");
  fs::remove(out);
  const RunResult r = runShell(dismantleBinary() + " render '" + kVise + "' --view planning -o '" + out +
                               "' --width 800 --height 600 --require T04__S016_Cube");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const auto image = loadPng(out);
  REQUIRE(image.width == 800);
  REQUIRE(image.height == 600);
  CHECK(fractionRed(image, 0, 0, 800, 600) > 0.02);
  const std::string plain = testOutput("render_vise_plain.png");
  REQUIRE(runShell(dismantleBinary() + " render '" + kVise + "' -o '" + plain + "' --width 800 --height 600").exitCode == 0);
  CHECK(fractionRed(loadPng(plain), 0, 0, 800, 600) < 0.0005);
}

TEST_CASE("render refuses bad input with a message naming the problem") {
  const std::string out = testOutput("never.png");
  RunResult r = runShell(dismantleBinary() + " render /nonexistent/model.obj -o '" + out + "'");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/nonexistent/model.obj") != std::string::npos);
  const std::string garbage = testOutput("garbage.glb");
  std::ofstream(garbage) << "glTF\x02\x00\x00\x00 truncated";
  r = runShell(dismantleBinary() + " render '" + garbage + "' -o '" + out + "'");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("garbage.glb") != std::string::npos);
  r = runShell(dismantleBinary() + " render '" + kVise + "' -o '" + out + "' --require no_such_part");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("no_such_part") != std::string::npos);
  r = runShell(dismantleBinary() + " render '" + kVise + "' --view phase:x");
  CHECK(r.exitCode == 2);  // no -o: usage
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("--screenshot renders the first complete frame of the workbench and exits") {
  const std::string out = testOutput("wb_screenshot.png");
  fs::remove(out);
  const RunResult r = runShell(isolated() + dismantleBinary() + " '" + kVise + "' --headless --width 1280 --height 720 --screenshot '" + out + "'");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const auto image = loadPng(out);
  REQUIRE(image.width == 1280);
  REQUIRE(image.height == 720);
}

TEST_CASE("a scripted headless session: edits change the picture, panels are there") {
  const std::string a = testOutput("script_a.png"), b = testOutput("script_b.png"), c = testOutput("script_c.png");
  const std::string full = testOutput("script_full.png"), state = testOutput("script_state.json");
  for (const auto& f : {a, b, c, full, state}) fs::remove(f);
  const std::string script = writeScript("session.txt",
                                         "# open, mark required, restyle, screenshots\n"
                                         "open " + kVise + "\n"
                                         "screenshot-view " + a + "\n"
                                         "select T04__S016_Cube\n"
                                         "require\n"
                                         "deselect\n"
                                         "screenshot-view " + b + "\n"
                                         "key T\n"
                                         "screenshot-view " + c + "\n"
                                         "screenshot " + full + "\n"
                                         "dump-state " + state + "\n"
                                         "quit\n");
  const RunResult r = runShell(isolated() + dismantleBinary() + " --headless --width 1280 --height 720 --script '" + script + "'");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const auto ia = loadPng(a), ib = loadPng(b), ic = loadPng(c);
  REQUIRE(ia.width > 0);
  REQUIRE(ib.width == ia.width);
  CHECK(fractionRed(ia, 0, 0, ia.width, ia.height) < 0.0005);
  CHECK(fractionRed(ib, 0, 0, ib.width, ib.height) > 0.02);  // the required part is red now
  CHECK(fractionDifferent(ia, ib, 20) > 0.02);
  CHECK(fractionDifferent(ib, ic, 20) > 0.01);  // transparent style
  const auto j = nlohmann::json::parse(readText(state));
  CHECK(j["required"] == nlohmann::json::array({"T04__S016_Cube"}));
  CHECK(j["style"] == "transparent");
  std::vector<std::string> panels = j["panels"];
  for (const char* p : {"parts", "properties", "log"})
    CHECK_MESSAGE(std::find(panels.begin(), panels.end(), p) != panels.end(), "panel " << p << " not drawn");
  const auto whole = loadPng(full);
  REQUIRE(whole.width == 1280);
  // Panels are drawn in the theme's panel colour at the left and right edges.
  auto panelColoured = [&](int x0, int x1) {
    int n = 0, hit = 0;
    for (int y = 100; y < 700; y += 7)
      for (int x = x0; x < x1; x += 5) {
        const auto* p = whole.pixel(x, y);
        ++n;
        hit += std::abs(p[0] - 37) < 6 && std::abs(p[1] - 39) < 6 && std::abs(p[2] - 43) < 6;
      }
    return double(hit) / n;
  };
  CHECK(panelColoured(5, 250) > 0.4);
  CHECK(panelColoured(1280 - 250, 1275) > 0.4);
}

TEST_CASE("scripts that go wrong stop with a message and a non-zero exit, never hang") {
  RunResult r = runShell(dismantleBinary() + " --headless --script '" + writeScript("bad1.txt", "open x\nfly away\n") + "'");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("line 2: unknown command 'fly'") != std::string::npos);
  r = runShell(isolated() + dismantleBinary() + " --headless --script '" +
               writeScript("bad2.txt", "open /nonexistent/thing.obj\nselect anything\nquit\n") + "'");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/nonexistent/thing.obj") != std::string::npos);
  r = runShell(isolated() + dismantleBinary() + " --headless --script '" +
               writeScript("bad3.txt", "open " + kVise + "\nselect no_such_part\nquit\n") + "'");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("no_such_part") != std::string::npos);
  r = runShell(isolated() + dismantleBinary() + " /nonexistent/model.obj --headless --screenshot '" + testOutput("x.png") + "'");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/nonexistent/model.obj") != std::string::npos);
}

TEST_CASE("without a display the workbench says so and renders the sample to a PNG") {
  const std::string dir = testOutput("nodisplay");
  fs::create_directories(dir);
  fs::remove(dir + "/dismantle-sample.png");
  const RunResult r = runShell("env -u DISPLAY " + isolated() + dismantleBinary() + " '" + kVise + "' --width 1024 --height 640", dir);
  INFO(r.err);
  CHECK(r.exitCode == 0);
  CHECK(r.err.find("no display") != std::string::npos);
  CHECK(r.err.find("dismantle-sample.png") != std::string::npos);
  CHECK(pngInfo(dir + "/dismantle-sample.png").width == 1024);
}
