// `dismantle info` on STEP files (issue 13): the AS1 assembly opens from the command line, and a
// cut copy gives one line naming the file and the problem, exit status 1.
#include <doctest/doctest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "engine/io/step_reader.h"
#include "preprocess_cli_util.h"

using namespace dismantle::preprocess_cli;

namespace {
const std::string kStep = std::string(DISMANTLE_TEST_DATA) + "/step_as1-oc-214/as1-oc-214.stp";
}

TEST_CASE("info opens the AS1 STEP file") {
  const RunResult r = runDismantle("info " + quote(kStep) + " --json");
  CAPTURE(r.err);
  if (!dismantle::stepImportBuiltIn()) {
    CHECK(r.exitCode == 1);
    CHECK(r.err.find("STEP import is not built in") != std::string::npos);
    return;
  }
  REQUIRE(r.exitCode == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["format"] == "step");
  CHECK(j["parts"].size() == 18);
  CHECK(j["groups"] == 9);
  CHECK(j["meshes"] == 5);
  CHECK(j["parts"][0]["name"] == "nut_1");
  CHECK(j["warnings"].empty());
  const RunResult top = runDismantle("info " + quote(kStep) + " --json --part-level top");
  REQUIRE(top.exitCode == 0);
  CHECK(nlohmann::json::parse(top.out)["parts"].size() == 4);
}

TEST_CASE("info on a truncated STEP file: one clear line") {
  ScratchDir dir;
  const std::string text = readFile(kStep);
  const std::string cut = dir.file("cut.step");
  writeFile(cut, text.substr(0, text.size() / 3));
  const RunResult r = runDismantle("info " + quote(cut));
  CAPTURE(r.err);
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("dismantle: " + cut + ": the STEP file is truncated") == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.out.empty());
}
