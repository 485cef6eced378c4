// The workspace file carries the preprocessing parameters (version 2) and still reads version 1
// files, which have none; bad parameters and versions from the future get clear errors.
#include "engine/plan/workspace_params.h"

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/error.h"
#include "engine/plan/planner.h"
#include "engine/plan/workspace.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

PreprocessParams unusualParams() {
  PreprocessParams p;
  p.sigma = 0.0312345678901234;  // not a short decimal: must come back bit for bit
  p.lambda = 7;
  p.tolerance = 0.123456789012345;  // τ in model units, bit for bit
  p.crackTolerance = 0.0021;
  p.fovDeg = 3.5;
  p.res = 3;
  p.contactD = 0.0123;
  p.stops = 99;
  p.fixed = {"p0", "p2"};
  p.separators = {"p5"};
  p.extraDirections = {Vec3(1, 1, 0), Vec3(0.1, -0.2, 0.3)};
  p.backend = "cpu";
  return p;
}

void checkSame(const PreprocessParams& a, const PreprocessParams& b) {
  CHECK(a.sigma == b.sigma);
  CHECK(a.lambda == b.lambda);
  CHECK(a.tolerance == b.tolerance);
  CHECK(a.crackTolerance == b.crackTolerance);
  CHECK(a.fovDeg == b.fovDeg);
  CHECK(a.res == b.res);
  CHECK(a.contactD == b.contactD);
  CHECK(a.stops == b.stops);
  CHECK(a.fixed == b.fixed);
  CHECK(a.separators == b.separators);
  CHECK(a.extraDirections == b.extraDirections);
  CHECK(a.backend == b.backend);
}

}  // namespace

TEST_CASE("workspace version 2 round-trips every preprocessing parameter exactly") {
  std::mt19937 rng(3);
  SyntheticScene s = randomSynthetic(8, rng, 1);
  Planner planner(s.as, s.info);
  Workspace ws;
  ws.modelFile = "m.obj";
  ws.params = unusualParams();
  ws.state = planner.state();
  const std::string text = encodeWorkspace(ws);
  CHECK(nlohmann::json::parse(text).at("version") == 2);
  const Workspace back = decodeWorkspace(text, "w.json", planner);
  REQUIRE(back.params.has_value());
  checkSame(*back.params, unusualParams());
  CHECK(back.state == ws.state);
  checkSame(paramsFromJson(paramsToJson(PreprocessParams{})), PreprocessParams{});
  // τ off (the thesis) has no JSON number: it is written "off" and read back as +inf.
  PreprocessParams off;
  off.tolerance = PreprocessParams::kToleranceOff;
  CHECK(paramsToJson(off).at("tolerance") == "off");
  CHECK(paramsFromJson(paramsToJson(off)).toleranceOff());
  nlohmann::json bad = paramsToJson(off);
  bad["tolerance"] = "wide";
  CHECK_THROWS_WITH(paramsFromJson(bad), doctest::Contains("tolerance must be a number or \"off\""));
}

TEST_CASE("a version 1 workspace (saved before parameters were recorded) still opens, without parameters") {
  std::mt19937 rng(3);
  SyntheticScene s = randomSynthetic(8, rng, 1);
  Planner planner(s.as, s.info);
  planner.setRequired(2, true);
  Workspace ws;
  ws.modelFile = "m.obj";
  ws.state = planner.state();
  // What the previous build wrote: version 1, no "preprocess" member.
  nlohmann::json old = nlohmann::json::parse(encodeWorkspace(ws));
  old["version"] = 1;
  REQUIRE_FALSE(old.contains("preprocess"));
  const Workspace back = decodeWorkspace(old.dump(1), "old.json", planner);
  CHECK_FALSE(back.params.has_value());
  CHECK(back.state == ws.state);
  CHECK(back.modelFile == "m.obj");
}

TEST_CASE("bad parameters and unknown versions are refused with the file named") {
  std::mt19937 rng(3);
  SyntheticScene s = randomSynthetic(8, rng, 1);
  Planner planner(s.as, s.info);
  Workspace ws;
  ws.params = PreprocessParams{};
  ws.state = planner.state();
  const nlohmann::json good = nlohmann::json::parse(encodeWorkspace(ws));
  auto refuses = [&](nlohmann::json j, const std::string& fragment) {
    try {
      decodeWorkspace(j.dump(), "bad.json", planner);
      FAIL("accepted: " << fragment);
    } catch (const InputError& e) {
      const std::string what = e.what();
      CHECK(what.find("bad.json") != std::string::npos);
      CHECK_MESSAGE(what.find(fragment) != std::string::npos, what);
    }
  };
  nlohmann::json j = good;
  j["version"] = 3;
  refuses(j, "version 3");
  j = good;
  j["preprocess"]["res"] = 4;
  refuses(j, "--res");
  j = good;
  j["preprocess"]["sigma"] = "wide";
  refuses(j, "preprocess parameters");
  j = good;
  j["preprocess"]["directions"] = {{0, 0, 0}};
  refuses(j, "--direction");
  j = good;
  j["preprocess"]["backend"] = "quantum";
  refuses(j, "--backend");
}
