// Issue 21, point 8: the Open dialog lists the files the workbench can open — models, workspaces
// and placed-OBJ assemblies, but not every .json (settings, instructions.json, dump-state) — and
// Recent forgets a file that failed to open.
#include "ui/workbench/file_dialog.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ui/render/gl_context.h"
#include "ui/workbench/settings.h"
#include "ui/workbench/shortcuts.h"
#include "ui/workbench/workbench.h"
#include "run_util.h"
#include "ui_test_util.h"
#include "workbench_util.h"

namespace fs = std::filesystem;
using namespace dismantle::ui;

namespace {
std::vector<std::string> listed(const FileDialog& d) {
  std::vector<std::string> names;
  for (const auto& e : d.entries()) names.push_back(e.path().filename().string());
  return names;
}
}  // namespace

TEST_CASE("the Open dialog lists models, workspaces and placed-OBJ files, not other JSON") {
  const fs::path dir = testOutput("file_dialog");
  fs::remove_all(dir);
  fs::create_directories(dir / "sub");
  auto write = [&](const std::string& name, const std::string& text) { std::ofstream(dir / name) << text; };
  write("a.obj", "v 0 0 0\n");
  write("b.glb", "x");
  write("workspace.json", "{\"format\": \"dismantle-workspace\", \"version\": 1}");
  write("poses.json", "{\"beam\": {\"final_state\": [0, 0, 0, 0, 0, 0]}}");
  write("instructions.json", "{\"model\": \"a.obj\", \"phases\": []}");
  write("notes.txt", "hello");
  auto context = createHeadlessContext(64, 64);
  Workbench wb(*context, "");
  REQUIRE(wb.runShortcut("Ctrl+O"));  // the dialog the user gets
  REQUIRE(wb.fileDialog().isOpen());
  wb.fileDialog().showFolder(dir);
  CHECK(listed(wb.fileDialog()) == std::vector<std::string>{"sub", "a.obj", "b.glb", "poses.json", "workspace.json"});
}

TEST_CASE("a recent file that fails to open leaves the Recent list") {
  const fs::path dir = testOutput("recent_failed");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string good = (dir / "good.obj").string(), bad = (dir / "bad.obj").string();
  fs::copy_file(DISMANTLE_TEST_DATA "/iv_vise/derived/vise.obj", good);
  fs::copy_file(DISMANTLE_TEST_DATA "/iv_vise/derived/vise.obj", bad);
  const std::string settingsFile = (dir / "settings.json").string();
  freshCache("cache_recent_failed");
  auto context = createHeadlessContext(320, 240);
  Workbench wb(*context, settingsFile);
  wb.setAutoPreprocess(false);
  for (const std::string& f : {bad, good}) {
    wb.openFile(f);
    frameUntilIdle(wb);
  }
  REQUIRE(wb.settings().recentFiles.size() == 2);
  std::ofstream(bad, std::ios::trunc) << "this is no OBJ\nf 1 2 3\n";  // broken since
  wb.openFile(bad);
  frameUntilIdle(wb);
  CHECK(wb.lastLoadFailed());
  CHECK(wb.settings().recentFiles == std::vector<std::string>{fs::path(good).lexically_normal().string()});
  const auto saved = nlohmann::json::parse(readText(settingsFile));
  CHECK(saved["recent"].size() == 1);
}
