// Issue 14: every panel's edit is a command on one undo timeline. A scripted session edits the
// crate through each panel — Parts (required, fixed, separator), Partitions (fuse, collapse),
// Properties (designate, erase a blocking relation), Preprocessing (σ, stops), Display (the
// background) — then undoes every edit: what dump-state reports equals the state at open, the
// document unmodified again; redoing them all gives the edited state back.
#include <doctest/doctest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "run_util.h"
#include "ui_test_util.h"

using nlohmann::json;

namespace {

// What a frame counter or a timer puts in dump-state, which no edit owns.
json withoutClocks(json j) {
  for (const char* k : {"frames", "frame", "preprocess_seconds"}) j.erase(k);
  return j;
}

}  // namespace

TEST_CASE("a session that edits through every panel and undoes it all is back at the state at open") {
  const std::string dir = testOutput("undo_everything");
  const std::string open = dir + "_open.json", edited = dir + "_edited.json", undone = dir + "_undone.json",
                    redone = dir + "_redone.json";
  const char* edits[] = {"require cargo_large",        "designate lid S(+z)",       "fuse cargo_small cargo_small#2",
                         "collapse cargo_small",       "erase cargo_large S(-z) crate", "param sigma 0.03",
                         "param stops 63",             "background 0.9,0.9,0.9 0.2,0.3,0.4",
                         "fix cargo_small#2",          "separator lid"};
  std::ofstream script(dir + ".txt");
  script << "autopreprocess off\nopen " DISMANTLE_SOURCE_DIR "/samples/crate.obj\nfix crate\npreprocess\n"
         << "dump-state " << open << "\n";
  for (const char* e : edits) script << e << "\n";
  script << "deselect\ndump-state " << edited << "\n";  // a fuse selects what it made
  for (std::size_t i = 0; i < std::size(edits); ++i) script << "undo\n";
  script << "deselect\ndump-state " << undone << "\n";
  for (std::size_t i = 0; i < std::size(edits); ++i) script << "redo\n";
  script << "deselect\ndump-state " << redone << "\nquit\n";
  script.close();
  const RunResult r = runShell("XDG_CONFIG_HOME=" + dir + "_config XDG_CACHE_HOME=" + dir + "_cache " +
                               dismantleBinary() + " --headless --width 1000 --height 640 --script '" + dir + ".txt'");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const json a = withoutClocks(json::parse(readText(open))), b = withoutClocks(json::parse(readText(edited)));
  const json c = withoutClocks(json::parse(readText(undone))), d = withoutClocks(json::parse(readText(redone)));
  // The edits changed what each panel shows.
  CHECK(b["required"] == json::array({"cargo_large"}));
  CHECK(b["plan"]["designated"].size() == 1);
  CHECK(b["params"]["sigma"] == doctest::Approx(0.03));
  CHECK(b["params"]["stops"] == 63);
  CHECK(b["separators"] == json::array({"lid"}));
  CHECK(b["look"] != a["look"]);
  CHECK(b["modified"] == true);
  // Undone, every fact is as it was at open; the differences, if any, are named.
  for (auto it = a.begin(); it != a.end(); ++it)
    CHECK_MESSAGE(c[it.key()] == it.value(), it.key() << " after undoing everything: " << c[it.key()].dump()
                                                      << ", at open: " << it.value().dump());
  CHECK(c == a);
  CHECK(c["modified"] == a["modified"]);
  CHECK(d == b);  // redone
}
