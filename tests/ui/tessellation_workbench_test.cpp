// Issue 13 in the workbench (in process, EGL): a STEP model's tessellation is a preprocessing
// parameter. Loading AS1 reports each shape it tessellates; changing the deflection loads it again
// meshed that way with the parameters and the required parts kept, marks the document modified,
// preprocesses for the new key, and a saved workspace reopens meshed the same way from the cache.
// Cancel stops a load and keeps what was open.
#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/io/step_reader.h"
#include "ui/render/gl_context.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {

const std::string kStep = DISMANTLE_TEST_DATA "/step_as1-oc-214/as1-oc-214.stp";

bool hasStage(const BackgroundTask& task, const std::string& name) {
  const auto stages = task.progress().stages();
  return std::any_of(stages.begin(), stages.end(), [&](const auto& s) { return s.name == name; });
}

// Fast parameters: this is about which meshes and information are used, not the relations.
void fastParams(Workbench& wb) {
  PreprocessParams p = wb.document().params;
  p.res = 1;
  p.stops = 8;
  p.lambda = 4;
  wb.setPreprocessParams(p, "parameters");
}

}  // namespace

TEST_CASE("workbench: a new deflection reloads AS1 meshed that way, keeps the problem, and the workspace keeps it") {
  if (!stepImportBuiltIn()) return;
  freshCache("cache_tessellation");
  auto context = createHeadlessContext(800, 600);
  Workbench wb(*context, "");
  wb.setAutoPreprocess(false);
  wb.openFile(kStep);
  frameUntilIdle(wb);
  REQUIRE(wb.document().hasModel());
  REQUIRE(wb.loadTask());
  CHECK(hasStage(*wb.loadTask(), "tessellating 1 of 5 shapes"));
  CHECK(hasStage(*wb.loadTask(), "tessellating 5 of 5 shapes"));
  CHECK(wb.document().tessellated());
  const std::size_t standard = wb.document().assembly->triangleCount();
  fastParams(wb);
  wb.runPreprocess();
  frameUntilIdle(wb);
  REQUIRE(wb.planSession());
  wb.setRequired({part(wb, "nut_1")}, true);
  wb.frame();

  wb.setAutoPreprocess(true);
  wb.retessellate(Tessellation{0.004, 0.5});
  frameUntilIdle(wb);
  const Document& doc = wb.document();
  CHECK(doc.tessellation.deflection == 0.004);
  CHECK(doc.assembly->triangleCount() < standard);
  CHECK(doc.modelHash.find("+mesh:0.004,0.5") != std::string::npos);
  CHECK(doc.modified);
  CHECK(doc.params.res == 1);  // the parameters stay
  REQUIRE(doc.info);
  CHECK(doc.info->modelHash == doc.modelHash);  // preprocessed for the new meshes
  REQUIRE(wb.planSession());
  CHECK(doc.isRequired(part(wb, "nut_1")));  // the edits stay

  const std::string ws = testOutput("tessellation_ws.json");
  REQUIRE(wb.saveWorkspaceAs(ws));
  std::ifstream in(ws);
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j["tessellation"]["deflection"] == 0.004);
  wb.closeDocument();
  wb.openFile(ws);
  frameUntilIdle(wb);
  CHECK(wb.document().tessellation.deflection == 0.004);
  CHECK(logged(wb, "static information loaded from"));
  CHECK(wb.document().isRequired(part(wb, "nut_1")));
}

TEST_CASE("workbench: Cancel stops loading a STEP file and keeps the open document") {
  if (!stepImportBuiltIn()) return;
  freshCache("cache_tessellation_cancel");
  auto context = createHeadlessContext(640, 480);
  Workbench wb(*context, "");
  wb.setAutoPreprocess(false);
  wb.openFile(DISMANTLE_TEST_DATA "/step_as1-oc-214/derived/as1-oc-214.obj");
  frameUntilIdle(wb);
  REQUIRE(wb.document().hasModel());
  wb.openFile(kStep);
  wb.cancelLoading();  // the read polls before translating and before each shape
  frameUntilIdle(wb);
  CHECK(logged(wb, "cancelled; the open document stays as it was"));
  CHECK(wb.document().path.find("as1-oc-214.obj") != std::string::npos);
}
