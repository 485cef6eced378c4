// Issue 17 on the command line: `plan --require rocker_arm` on the rocker_cover sample removes the
// arm with the parts it cannot be separated from in one step (JSON: "inseparable": true, every
// part named), and an unsolved plan's diagnosis starts with its sentence (text and JSON).
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "preprocess_cli_util.h"

using namespace dismantle::preprocess_cli;
using nlohmann::json;

namespace {

std::string sample(const std::string& name) { return std::string(DISMANTLE_SOURCE_DIR) + "/samples/" + name; }

}  // namespace

TEST_CASE("plan on rocker_cover: the arm comes out with its shaft and spacer as one inseparable step") {
  ScratchDir dir;
  const std::string info = dir.file("rocker.dsi");
  const RunResult pre =
      runDismantle("preprocess " + quote(sample("rocker_cover.obj")) + " -o " + quote(info) + " --fixed head");
  REQUIRE_MESSAGE(pre.exitCode == 0, pre.err);
  const RunResult r = runDismantle("plan " + quote(info) + " --require rocker_arm --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const json j = json::parse(r.out);
  CHECK(j["solved"] == true);
  REQUIRE(j["sequence"].size() == 5);
  const json& last = j["sequence"].back();
  CHECK(last["parts"] == json::array({"rocker_shaft", "rocker_arm", "spacer"}));
  CHECK(last["inseparable"] == true);
  const std::string sentence =
      "rocker_arm comes out together with rocker_shaft and spacer (they cannot be separated by the evaluated motions)";
  CHECK(last["note"] == sentence);
  for (std::size_t k = 0; k + 1 < j["sequence"].size(); ++k) CHECK_FALSE(j["sequence"][k].contains("inseparable"));
  REQUIRE(j["inseparable"].size() == 1);
  CHECK(j["inseparable"][0]["partition"] == last["partition"]);
  const RunResult text = runDismantle("plan " + quote(info) + " --require rocker_arm");
  CHECK(text.exitCode == 0);
  CHECK(text.out.find("solved, 5 steps") != std::string::npos);
  CHECK(text.out.find(sentence) != std::string::npos);
}

TEST_CASE("plan: an unsolved plan's diagnosis starts with the stuck partition's sentence, the table under it") {
  ScratchDir dir;
  const std::string info = dir.file("crate.dsi");
  const RunResult pre =
      runDismantle("preprocess " + quote(sample("crate.obj")) + " -o " + quote(info) + " --fixed crate");
  REQUIRE_MESSAGE(pre.exitCode == 0, pre.err);
  // The lid designated down into the fixed crate: the large cargo stays under it and the small ones.
  const std::string args = " --require cargo_large --designate 'lid=S(-z)'";
  const RunResult r = runDismantle("plan " + quote(info) + args + " --json");
  CHECK(r.exitCode == 4);
  const json j = json::parse(r.out);
  REQUIRE_FALSE(j["problems"].empty());
  const json& lead = j["problems"][0];
  CHECK(lead["reason"] == "stuck");
  const std::string sentence = lead["sentence"];
  CHECK(sentence.rfind("cargo_large is stuck: ", 0) == 0);
  CHECK(sentence.find("would free it along") != std::string::npos);
  CHECK(lead.contains("freed_by_removing"));
  const RunResult text = runDismantle("plan " + quote(info) + args);
  CHECK(text.exitCode == 4);
  const std::size_t first = text.out.find('\n') + 1;  // after the summary line
  CHECK(text.out.compare(first, sentence.size() + 3, "  " + sentence + "\n") == 0);
  // The per-action table folded under it, grouped by blockers: the crate holds most actions.
  CHECK(text.out.find("\n      crate (", first) != std::string::npos);
  CHECK(text.out.find(" S(+z)", first) != std::string::npos);
}
