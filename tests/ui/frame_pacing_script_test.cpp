// The headless workbench waiting on preprocessing draws a few frames per second, not 60, so the
// task keeps the cores (issue 11: the workbench no slower than the command line).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_util.h"
#include "ui_test_util.h"
#include "ui/workbench/frame_pacer.h"

TEST_CASE("a script waiting on preprocessing lets the task run with few frames drawn") {
  const std::string dir = testOutput("frame_pacing");
  std::filesystem::remove_all(dir);  // an empty cache: the preprocessing really runs
  std::filesystem::create_directories(dir);
  const std::string before = dir + "/before.json", after = dir + "/after.json", script = dir + "/s.txt";
  std::ofstream(script) << "autopreprocess off\nopen " DISMANTLE_SOURCE_DIR "/samples/press.obj\ndump-state " << before
                        << "\npreprocess\ndump-state " << after << "\nquit\n";
  const RunResult r = runShell("XDG_CONFIG_HOME=" + dir + " XDG_CACHE_HOME=" + dir + " " + dismantleBinary() +
                               " --headless --script '" + script + "'");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const auto a = nlohmann::json::parse(readText(before)), b = nlohmann::json::parse(readText(after));
  const double seconds = b["preprocess_seconds"].get<double>();
  const long frames = b["frames"].get<long>() - a["frames"].get<long>();
  MESSAGE("preprocessing took " << seconds << " s in the background, " << frames << " frames drawn meanwhile");
  REQUIRE(seconds > 0);
  // At kBusySeconds a frame, plus a few around the start and the end; at the display's pace it
  // would be 60 a second.
  CHECK(frames <= 4 + static_cast<long>(1.5 * seconds / dismantle::ui::kBusySeconds));
}
