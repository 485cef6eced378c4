// Issue 21 on the command line: `dismantle plan` on AS1 starts from the file's subassemblies, so
// requiring l-bracket_1 dissolves the ones that cannot come off as one and says so (text and
// JSON "dissolved"); --flat-tree plans without them, to the same number of steps.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "preprocess_cli_util.h"

using namespace dismantle::preprocess_cli;
using nlohmann::json;

TEST_CASE("plan on AS1: the file's tree, the dissolved subassemblies reported, --flat-tree without them") {
  ScratchDir dir;
  const std::string model = std::string(DISMANTLE_TEST_DATA) + "/step_as1-oc-214/derived/as1-oc-214.glb";
  const std::string info = dir.file("as1.dsi");
  REQUIRE(runDismantle("preprocess " + quote(model) + " -o " + quote(info) + " --quiet").exitCode == 0);

  const RunResult text = runDismantle("plan " + quote(info) + " --require l-bracket_1");
  CHECK(text.exitCode == 0);
  CHECK(text.out.find("l-bracket-assembly_1 cannot come off as one: planned with its parts separately") != std::string::npos);

  const RunResult r = runDismantle("plan " + quote(info) + " --require l-bracket_1 --json");
  REQUIRE(r.exitCode == 0);
  const json j = json::parse(r.out);
  CHECK(j["solved"] == true);
  bool bracket = false;
  for (const json& d : j["dissolved"]) {
    CHECK(d["sentence"].get<std::string>() == d["name"].get<std::string>() + " cannot come off as one: planned with its parts separately");
    CHECK(d["parts"].size() >= 2);
    bracket = bracket || d["name"] == "l-bracket-assembly_1";
  }
  CHECK(bracket);

  const RunResult flat = runDismantle("plan " + quote(info) + " --require l-bracket_1 --json --flat-tree");
  REQUIRE(flat.exitCode == 0);
  const json f = json::parse(flat.out);
  CHECK(f["solved"] == true);
  CHECK(f["dissolved"].empty());
  CHECK(f["sequence"].size() == j["sequence"].size());
}

TEST_CASE("info lists the file's subassemblies: AS1's nested tree, none for an OBJ") {
  const std::string model = std::string(DISMANTLE_TEST_DATA) + "/step_as1-oc-214/derived/as1-oc-214.glb";
  const RunResult r = runDismantle("info " + quote(model) + " --json");
  REQUIRE(r.exitCode == 0);
  const json j = json::parse(r.out);
  const json& subs = j["subassemblies"];
  REQUIRE(subs.size() == 9);  // rod-assembly, 2 l-bracket assemblies, 6 nut-bolt assemblies
  int nested = 0;
  for (const json& s : subs) {
    const int parent = s["parent"].get<int>();
    REQUIRE(parent < static_cast<int>(subs.size()));
    if (parent >= 0) {
      ++nested;
      CHECK(subs[std::size_t(parent)]["name"].get<std::string>().rfind("l-bracket-assembly", 0) == 0);
      CHECK(s["name"].get<std::string>().rfind("nut-bolt-assembly", 0) == 0);
      CHECK(s["parts"].size() == 2);
    }
  }
  CHECK(nested == 6);
  const RunResult text = runDismantle("info " + quote(model));
  CHECK(text.out.find("subassemblies 9 (the file's assembly tree)") != std::string::npos);

  const RunResult obj = runDismantle("info " + quote(std::string(DISMANTLE_SOURCE_DIR) + "/samples/press.obj") + " --json");
  REQUIRE(obj.exitCode == 0);
  CHECK(json::parse(obj.out)["subassemblies"].empty());
}
