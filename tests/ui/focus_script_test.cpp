// The focus partition through the real binary's scripts (`focus NAME`, `focus parent`,
// `focus root`, the Enter / Backspace keys): what dump-state reports, what the view shows, and
// the errors of a focus that cannot be.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "run_util.h"
#include "ui_test_util.h"

namespace {

const std::string kBlocks = DISMANTLE_SOURCE_DIR "/samples/blocks_3x2x2.obj";

std::string writeScript(const std::string& name, const std::string& text) {
  const std::string path = testOutput(name);
  std::ofstream(path) << text;
  return path;
}

std::string isolated() {
  return "XDG_CONFIG_HOME=" + testOutput("config_focus") + " XDG_CACHE_HOME=" + testOutput("cache_focus_script") + " ";
}

nlohmann::json readJson(const std::string& path) { return nlohmann::json::parse(readText(path)); }

std::set<std::string> names(const nlohmann::json& a) { return {a.begin(), a.end()}; }

}  // namespace

TEST_CASE("script: focus NAME shows that partition's children, focus parent goes back") {
  const std::string s0 = testOutput("focus_s0.json"), s1 = testOutput("focus_s1.json"),
                    s2 = testOutput("focus_s2.json"), s3 = testOutput("focus_s3.json");
  const std::string v0 = testOutput("focus_v0.png"), v1 = testOutput("focus_v1.png"), v2 = testOutput("focus_v2.png");
  for (const auto& f : {s0, s1, s2, s3, v0, v1, v2}) std::filesystem::remove(f);
  // F = the four blocks with i ≤ 1, k = 0; inside it G = two of them (fused while F is the focus:
  // NAME then means the child of the focus holding NAME).
  const std::vector<std::string> lines = {
      "open " + kBlocks,
      "fuse block_0_0_0 block_1_0_0 block_0_1_0 block_1_1_0",
      "deselect",
      "screenshot-view " + v0,
      "dump-state " + s0,
      "focus block_0_0_0",
      "fuse block_0_0_0 block_1_0_0",
      "deselect",
      "screenshot-view " + v1,
      "dump-state " + s1,
      "select-partition block_1_0_0",
      "key Enter",
      "dump-state " + s2,
      "key Backspace",
      "focus parent",
      "deselect",
      "screenshot-view " + v2,
      "dump-state " + s3,
      "quit",
  };
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  const std::string script = writeScript("focus_session.txt", text);
  const RunResult r =
      runShell(isolated() + dismantleBinary() + " --headless --width 1100 --height 700 --script '" + script + "'");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);

  const auto st0 = readJson(s0), st1 = readJson(s1), st2 = readJson(s2), st3 = readJson(s3);
  CHECK(st0["focus"] == "P0");
  CHECK(st0["shown_parts"].size() == 12);
  CHECK(st0["working_set"].size() == 9);  // F and the eight other blocks

  // Inside F: its children are G and two blocks; only F's four blocks are shown, the rest ghosts.
  CHECK(st1["focus_path"].size() == 2);
  CHECK(st1["working_set"].size() == 3);
  CHECK(names(st1["shown_parts"]) == std::set<std::string>{"block_0_0_0", "block_1_0_0", "block_0_1_0", "block_1_1_0"});
  CHECK(st1["ghost_parts"].size() == 8);
  // Enter on the selected G: its children are two parts.
  CHECK(st2["focus_path"].size() == 3);
  CHECK(names(st2["working_set"]) == std::set<std::string>{"block_0_0_0", "block_1_0_0"});
  CHECK(names(st2["shown_parts"]) == std::set<std::string>{"block_0_0_0", "block_1_0_0"});
  // Backspace and `focus parent`: back at P0 with everything shown, and the same picture.
  CHECK(st3["focus"] == "P0");
  CHECK(st3["shown_parts"].size() == 12);
  const auto i0 = loadPng(v0), i1 = loadPng(v1), i2 = loadPng(v2);
  REQUIRE(i0.width > 0);
  MESSAGE("focus view differs from P0 in " << fractionDifferent(i0, i1, 24)
                                           << " of the pixels; back at P0: " << fractionDifferent(i0, i2, 8));
  CHECK(fractionDifferent(i0, i1, 24) > 0.05);
  CHECK(fractionDifferent(i0, i2, 8) < 0.002);
}

TEST_CASE("script: a focus that cannot be is an error naming the line") {
  auto run = [](const std::string& name, const std::string& body) {
    return runShell(isolated() + dismantleBinary() + " --headless --script '" +
                    writeScript(name, "open " + kBlocks + "\n" + body + "quit\n") + "'");
  };
  RunResult r = run("focus_bad1.txt", "focus block_0_0_0\n");  // a part: no children
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("line 2") != std::string::npos);
  CHECK(r.err.find("no children") != std::string::npos);
  r = run("focus_bad2.txt", "focus parent\n");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("P0 already") != std::string::npos);
  r = run("focus_bad3.txt", "fuse block_0_0_0 block_1_0_0\nfocus block_0_0_0\nfocus block_2_1_1\n");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("outside the focus") != std::string::npos);
  r = run("focus_ok.txt", "fuse block_0_0_0 block_1_0_0\nfocus block_0_0_0\nfocus root\n");
  CHECK(r.exitCode == 0);
}
