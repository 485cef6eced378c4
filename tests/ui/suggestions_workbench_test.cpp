// Issue 12 in the Workbench (in process, EGL): a stuck plan lists the subassembly that would
// leave as one (what dump-state reports, in the Plan panel's order); fusing it solves the plan,
// undo brings the stuck plan back, and "fuse all suggestions" solves it again; the scripted
// commands do the same and refuse what cannot be.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "ui/render/gl_context.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {

nlohmann::json planState(Workbench& wb) { return nlohmann::json::parse(wb.stateJson())["plan"]; }

}  // namespace

TEST_CASE("workbench: the interlocked combs are suggested, fusing one solves, undo, fuse all") {
  freshCache("cache_suggestions");
  auto context = createHeadlessContext(900, 600);
  Workbench wb(*context, "");
  wb.setAutoPreprocess(false);
  wb.openFile(DISMANTLE_SOURCE_DIR "/samples/fused_pair.obj");
  frameUntilIdle(wb);
  wb.setFixed({part(wb, "A")}, true);
  wb.runPreprocess();
  frameUntilIdle(wb, 300);
  REQUIRE(wb.planSession() != nullptr);
  wb.setRequired({part(wb, "B")}, true);
  for (int i = 0; i < 3; ++i) wb.frame();  // the Plan panel draws the suggestions

  nlohmann::json p = planState(wb);
  CHECK(p["solved"] == false);
  REQUIRE(p["suggestions"].size() >= 1);
  CHECK(p["suggestions"][0].get<std::string>().rfind("fuse B with C: together they leave along S(+x)", 0) == 0);

  REQUIRE(wb.fuseSuggestion(0));
  p = planState(wb);
  CHECK(p["solved"] == true);
  CHECK(p["suggestions"].empty());
  CHECK(p["fused"].size() == 1);
  CHECK_FALSE(wb.fuseSuggestion(0));  // none left: refused, nothing changes
  CHECK(planState(wb)["solved"] == true);

  wb.undo();
  CHECK(planState(wb)["solved"] == false);
  REQUIRE(wb.fuseAllSuggestions());
  CHECK(planState(wb)["solved"] == true);
  CHECK_FALSE(wb.fuseAllSuggestions());
  for (int i = 0; i < 3; ++i) wb.frame();
}
