// Issue 21: a part fixed after preprocessing must not cost a new run when the saved workspace is
// reopened: the cached information (made with fewer fixed parts) serves planning, the planner
// holds the part fixed, and the log says so.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_util.h"
#include "ui_test_util.h"

TEST_CASE("reopening a workspace with a part fixed after preprocessing loads the cached information") {
  const std::string dir = testOutput("workspace_reopen");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string env = "XDG_CONFIG_HOME=" + dir + " XDG_CACHE_HOME=" + dir + " ";
  const auto run = [&](const std::string& name, const std::string& script) {
    std::ofstream(dir + "/" + name) << script;
    const RunResult r = runShell(env + dismantleBinary() + " --headless --script '" + dir + "/" + name + "'");
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    return r;
  };
  run("first.txt", "open " DISMANTLE_SOURCE_DIR "/samples/press.obj\nwait\nfix base\nrequire platen\nsave " + dir +
                       "/w.json\nquit\n");
  run("again.txt", "open " + dir + "/w.json\nwait\ndump-state " + dir + "/s.json\nquit\n");
  const auto state = nlohmann::json::parse(readText(dir + "/s.json"));
  CHECK(state["preprocessed"] == true);
  CHECK(state["preprocess_seconds"] == 0.0);  // no run: the cache served
  CHECK(state["fixed"] == nlohmann::json::array({"base"}));
  CHECK(state["plan"]["solved"] == true);
}
