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
  openSample(wb, "fused_pair", "A");
  wb.setRequired({part(wb, "B")}, true);
  for (int i = 0; i < 3; ++i) wb.frame();  // the Plan panel draws the suggestions

  nlohmann::json p = planState(wb);
  CHECK(p["solved"] == false);
  REQUIRE(p["suggestions"].size() >= 1);
  CHECK(p["suggestions"][0].get<std::string>().rfind("fuse B with C: together they leave along S(+x)", 0) == 0);

  // The suggestion under the mouse is outlined in the view in place of the diagnosis (whose
  // outline is off here, so only the preview outlines anything).
  const auto outlined = [&] { return nlohmann::json::parse(wb.stateJson())["outlined_parts"]; };
  wb.setShowProblems(false);
  wb.frame();
  CHECK(outlined().empty());
  wb.previewSuggestion(0);
  wb.frame();
  CHECK(outlined() == nlohmann::json::array({"B", "C"}));
  wb.previewSuggestion(-1);
  wb.frame();
  CHECK(outlined().empty());
  wb.setShowProblems(true);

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
