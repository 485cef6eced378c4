// Closing the real workbench (the binary, scripted, headless on EGL) while preprocessing runs
// (issue 5): the process exits at once with code 0, the task cancelled, nothing half-written in
// the cache; with unsaved edits it asks first, and "cancel" keeps it open, "save" writes the
// workspace and then exits. Cancelling midway and running again gives complete results. The
// press takes seconds to preprocess even on a fast machine, so each close lands mid-task.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_util.h"
#include "ui_test_util.h"

namespace fs = std::filesystem;

namespace {

const std::string kPress = DISMANTLE_SOURCE_DIR "/samples/press.obj";

// Private settings and an empty cache for one run; the cache folder is returned.
std::string isolatedEnv(const std::string& name, std::string& cacheDir) {
  cacheDir = testOutput(name + "_cache");
  fs::remove_all(cacheDir);
  return "XDG_CONFIG_HOME=" + testOutput(name + "_config") + " XDG_CACHE_HOME=" + cacheDir + " ";
}

int cachedFiles(const std::string& cacheDir) {
  int n = 0;
  std::error_code ec;
  for (const auto& f : fs::recursive_directory_iterator(cacheDir, ec)) n += f.path().extension() == ".dstat";
  return n;
}

// The seconds the workbench said it took to stop its background work; −1 when it did not say.
// (Plain string search: <regex> trips GCC 12's maybe-uninitialized warning in the ASan build.)
double cancelSeconds(const std::string& err) {
  const std::string said = "background work cancelled on close in ";
  const auto at = err.find(said);
  if (at == std::string::npos) return -1;
  return std::strtod(err.c_str() + at + said.size(), nullptr);
}

// What a user calls prompt: the window is gone within 3 s of the close. Under AddressSanitizer
// (CI's second pass, on 2 loaded cores) every instruction costs several times more, the last
// uninterruptible piece of work included, so the bound scales with it.
#ifdef __SANITIZE_ADDRESS__
constexpr double kPromptSeconds = 3.0 * 4;
#else
constexpr double kPromptSeconds = 3.0;
#endif

RunResult runScript(const std::string& env, const std::string& name, const std::string& text) {
  const std::string script = testOutput(name + ".txt");
  writeFileForTest(script, text);
  // timeout: a hang fails the test instead of stalling the suite.
  return runShell(env + "timeout 300 " + dismantleBinary() + " --headless --width 1000 --height 700 --script '" +
                  script + "'");
}

}  // namespace

TEST_CASE("closing while preprocessing runs exits promptly with code 0 and caches nothing half done") {
  std::string cache;
  const std::string env = isolatedEnv("close_busy", cache);
  const auto t0 = std::chrono::steady_clock::now();
  const RunResult r = runScript(env, "close_busy", "open " + kPress + "\nwait-stage blocking\nclose\n");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(r.err);
  CHECK(r.exitCode == 0);
  const double stop = cancelSeconds(r.err);
  MESSAGE("closed during blocking: the task stopped in " << stop << " s; the run took " << seconds << " s");
  CHECK(stop >= 0);
  CHECK(stop < kPromptSeconds);
  CHECK(cachedFiles(cache) == 0);
}

TEST_CASE("cancel midway, run again, then close with unsaved edits during a third run: asked, saved, exits") {
  std::string cache;
  const std::string env = isolatedEnv("close_unsaved", cache);
  const std::string ws = testOutput("close_unsaved_ws.json"), afterCancel = testOutput("close_unsaved_s0.json");
  fs::remove(ws);
  fs::remove(afterCancel);
  // One script line per source line.
  // clang-format off
  const RunResult r = runScript(env, "close_unsaved",
                                "autopreprocess off\n"
                                "open " + kPress + "\n"
                                "preprocess\n"
                                "wait-stage contacts\n"
                                "cancel\n"
                                "dump-state " + afterCancel + "\n"  // waits until the task has ended
                                "preprocess\n"                      // again, to the end this time
                                "require platen\n"
                                "plan solved\n"
                                "save " + ws + "\n"
                                "require column\n"  // not saved
                                "param sigma 0.03\n"
                                "preprocess\n"
                                "wait-stage shrinking\n"
                                "close\n"
                                "answer cancel\n"  // stays open, still preprocessing
                                "close\n"
                                "answer save\n");  // saves to the workspace, then exits
  // clang-format on
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const auto s0 = nlohmann::json::parse(readText(afterCancel));
  CHECK(s0["preprocessed"] == false);  // the cancelled run left no static information behind
  CHECK(s0["busy"] == false);
  const double stop = cancelSeconds(r.err);
  CHECK(stop >= 0);
  CHECK(stop < kPromptSeconds);
  // The workspace has both required parts and the parameters set before closing.
  const auto w = nlohmann::json::parse(readText(ws));
  CHECK(w["preprocess"]["sigma"] == 0.03);
  int required = 0;
  for (const auto& p : w["partitions"]) required += p.value("required", false);
  CHECK(required == 2);
  CHECK(cachedFiles(cache) == 1);  // the complete second run; the cancelled ones wrote nothing
}
