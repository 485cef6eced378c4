// The workspace keeps how its STEP / IGES model was tessellated (issue 13), so reopening it meshes
// the model the same way and finds the static information made for that; files without it load
// with the defaults; a bad value is refused naming the file.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/error.h"
#include "engine/plan/planner.h"
#include "engine/plan/workspace.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

TEST_CASE("workspace round trip of the tessellation, files without it have none") {
  std::mt19937 rng(5);
  SyntheticScene s = randomSynthetic(6, rng, 1);
  Planner planner(s.as, s.info);
  Workspace ws;
  ws.modelFile = "as1.stp";
  ws.state = planner.state();
  ws.tessellation = Tessellation{0.00037, 0.31};  // not short decimals: must come back bit for bit
  const std::string text = encodeWorkspace(ws);
  const Workspace back = decodeWorkspace(text, "w.json", planner);
  REQUIRE(back.tessellation.has_value());
  CHECK(*back.tessellation == *ws.tessellation);

  nlohmann::json old = nlohmann::json::parse(text);
  old.erase("tessellation");
  CHECK_FALSE(decodeWorkspace(old.dump(), "w.json", planner).tessellation.has_value());

  nlohmann::json bad = nlohmann::json::parse(text);
  bad["tessellation"]["deflection"] = 0.5;
  CHECK_THROWS_WITH(decodeWorkspace(bad.dump(), "w.json", planner), doctest::Contains("deflection must be in (0, 0.1]"));
  bad["tessellation"] = "fine";
  CHECK_THROWS_WITH(decodeWorkspace(bad.dump(), "w.json", planner), doctest::Contains("w.json"));
}
