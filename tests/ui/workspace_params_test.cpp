// A saved workspace carries the preprocessing parameters and the up-axis choice (issue 5):
// reopening it in a fresh workbench restores them and finds the static information cached for
// exactly those parameters (no preprocessing run); a workspace of the previous format (version
// 1, no parameters) still opens with its edits.
#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/plan/workspace.h"
#include "run_util.h"
#include "ui/render/gl_context.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {
const std::string kBlocks = DISMANTLE_SOURCE_DIR "/samples/blocks_3x2x2.obj";
}

TEST_CASE("a workspace restores the preprocessing parameters and up axis, and finds their cached results") {
  freshCache("cache_ws_params");
  const std::string wsFile = testOutput("ws_params.json");
  std::filesystem::remove(wsFile);
  auto context = createHeadlessContext(800, 600);
  {
    Workbench wb(*context, "");
    wb.setAutoPreprocess(false);
    wb.openFile(kBlocks);
    frameUntilIdle(wb);
    REQUIRE(wb.document().hasModel());
    PreprocessParams p = wb.document().params;
    p.sigma = 0.01;
    p.lambda = 5;
    p.fovDeg = 3;
    p.res = 3;
    p.stops = 63;
    p.extraDirections = {Vec3(1, 1, 0)};
    p.backend = "cpu";
    wb.setPreprocessParams(p, "parameters");
    wb.setFixed({0}, true);
    wb.runPreprocess();
    frameUntilIdle(wb);
    REQUIRE(wb.document().info != nullptr);
    REQUIRE(wb.document().info->params.stops == 63);
    wb.setUpAxis(UpAxis::Y);  // the model's own is Z
    wb.selectByName({"block_1_0_0"}, false);
    wb.setRequired(wb.selection(), true);
    REQUIRE(wb.saveWorkspaceAs(wsFile));
  }
  {
    // With default parameters the same model has no cache entry: the key includes them.
    Workbench wb(*context, "");
    wb.setAutoPreprocess(false);
    wb.openFile(wsFile);
    frameUntilIdle(wb);
    REQUIRE(wb.document().hasModel());
    CHECK(logged(wb, "static information loaded from"));
    CHECK_FALSE(logged(wb, "preprocessing blocks"));
    REQUIRE(wb.document().info != nullptr);
    CHECK(wb.document().info->params.stops == 63);
    CHECK(wb.document().info->params.sigma == 0.01);
    const PreprocessParams& p = wb.document().params;
    CHECK(p.sigma == 0.01);
    CHECK(p.lambda == 5);
    CHECK(p.fovDeg == 3);
    CHECK(p.res == 3);
    CHECK(p.stops == 63);
    CHECK(p.backend == "cpu");
    REQUIRE(p.extraDirections.size() == 1);
    CHECK(p.extraDirections[0] == Vec3(1, 1, 0));
    CHECK(p.fixed == std::vector<std::string>{"block_0_0_0"});
    CHECK(wb.upAxis() == UpAxis::Y);
    CHECK_FALSE(wb.camera().zUp);
    CHECK(wb.document().isRequired(1));
    CHECK_FALSE(wb.document().modified);
  }
  {
    // Other parameters in the workspace, no cached results for them: preprocessing runs with
    // them (not with the cached ones), and the edits land afterwards.
    nlohmann::json j = nlohmann::json::parse(readText(wsFile));
    j["preprocess"]["stops"] = 31;
    writeFileForTest(wsFile, j.dump(1));
    Workbench wb(*context, "");
    wb.openFile(wsFile);
    frameUntilIdle(wb);
    REQUIRE(wb.document().info != nullptr);
    CHECK(logged(wb, "preprocessed in"));
    CHECK(wb.document().info->params.stops == 31);
    CHECK(wb.document().params.stops == 31);
    CHECK(wb.document().isRequired(1));
  }
}

TEST_CASE("a version 1 workspace (no parameters) opens with its edits and the model's latest results") {
  freshCache("cache_ws_v1");
  const std::string wsFile = testOutput("ws_v1.json");
  auto context = createHeadlessContext(800, 600);
  {
    Workbench wb(*context, "");
    wb.openFile(kBlocks);
    frameUntilIdle(wb);
    REQUIRE(wb.document().info != nullptr);
    wb.selectByName({"block_2_1_1"}, false);
    wb.setRequired(wb.selection(), true);
    REQUIRE(wb.saveWorkspaceAs(wsFile));
  }
  nlohmann::json j = nlohmann::json::parse(readText(wsFile));
  j.erase("preprocess");
  j["version"] = 1;
  writeFileForTest(wsFile, j.dump(1));
  Workbench wb(*context, "");
  wb.setAutoPreprocess(false);
  wb.openFile(wsFile);
  frameUntilIdle(wb);
  CHECK(logged(wb, "static information loaded from"));
  CHECK(logged(wb, "applied"));
  const auto p = wb.document().assembly->findPart("block_2_1_1");
  REQUIRE(p);
  CHECK(wb.document().isRequired(*p));
  CHECK(wb.document().params.stops == 255);
}
