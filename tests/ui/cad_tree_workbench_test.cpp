// Issue 21 in the workbench (in process, EGL): AS1 opens with the file's subassemblies as named
// partitions (a window screenshot of the tree is written for a look), requiring l-bracket_1 plans
// with the stuck ones dissolved and says so in the log; the vise's unity block: its plan says why
// it leaves whole, Flatten on it says why it does nothing, Collapse releases it; `animation on`
// after a stuck plan says the plan is not solved, not "mark a part required".
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "ui/render/gl_context.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {

// A workbench drawing into an EGL surface of w x h, in a static-information cache of its own.
struct OpenBench {
  std::unique_ptr<GlContext> context;
  std::unique_ptr<Workbench> wb;
  OpenBench(const std::string& cache, int w, int h) : context((freshCache(cache), createHeadlessContext(w, h))) {
    wb = std::make_unique<Workbench>(*context, "");
  }
};

}  // namespace


TEST_CASE("workbench: AS1's partition tree is the file's, by name, and l-bracket_1 plans with the stuck ones dissolved") {
  OpenBench bench("cache_cad_tree_as1", 1200, 720);
  Workbench& wb = *bench.wb;
  openModel(wb, DISMANTLE_TEST_DATA "/step_as1-oc-214/derived/as1-oc-214.glb");
  PlanSession& s = *wb.planSession();
  const int bracket = s.planner().tree().findNamed("l-bracket-assembly_1");
  REQUIRE(bracket > 0);
  CHECK(s.label(bracket) == "l-bracket-assembly_1");
  CHECK(s.planner().tree().findNamed("nut-bolt-assembly_2#2") > 0);
  wb.requestScreenshot(testOutput("cad_tree_as1.png"));  // the Partitions panel, for a look
  for (int i = 0; i < 3; ++i) wb.frame();

  wb.setRequired({part(wb, "l-bracket_1")}, true);
  wb.frame();
  CHECK(logged(wb, "l-bracket-assembly_1 cannot come off as one: planned with its parts separately"));
  const nlohmann::json state = nlohmann::json::parse(wb.stateJson());
  CHECK(state["plan"]["solved"] == true);
  CHECK_FALSE(wb.planSession()->planner().tree().valid(bracket));
  // Undo takes the requirement back with the dissolving.
  wb.undo();
  CHECK(wb.planSession()->planner().tree().valid(bracket));
}

TEST_CASE("workbench: the vise opens as one unity block, Flatten on it says why it does nothing, Collapse releases it") {
  // The vise names no group, so its parts are its 7 top-level groups, which interpenetrate: 10
  // of their 21 pairs are unities (§3.4.1.1), one cluster, so the planner starts from one block.
  OpenBench bench("cache_cad_tree_vise", 900, 600);
  Workbench& wb = *bench.wb;
  openModel(wb, DISMANTLE_TEST_DATA "/iv_vise/vise.iv");
  PlanSession& s = *wb.planSession();
  const auto& top = s.planner().tree().node(PartitionTree::kRoot).children;
  REQUIRE(top.size() == 1);
  const int block = top[0];
  CHECK(s.planner().tree().node(block).parts.size() == std::size_t(wb.document().partCount()));
  // Its first plan takes the block out whole and says why.
  wb.setRequired({0}, true);
  CHECK(s.plan().solved);
  const nlohmann::json state = nlohmann::json::parse(wb.stateJson());
  REQUIRE(state["plan"]["inseparable"].size() == 1);
  CHECK(state["plan"]["inseparable"][0].get<std::string>().find("cannot be separated by the evaluated motions") !=
        std::string::npos);
  // Flatten changes nothing on a partition of parts: no edit, and the log says why and what would.
  const std::uint64_t edits = wb.planEdits();
  wb.flattenPartition(block);
  CHECK(wb.planEdits() == edits);
  CHECK(logged(wb, "holds only parts already, nothing to flatten; Collapse releases them into its parent (the planner "
                   "fused them because no evaluated motion separates them: a unity"));
  wb.collapsePartition(block);
  CHECK(s.planner().tree().node(PartitionTree::kRoot).children.size() == std::size_t(wb.document().partCount()));
  CHECK_FALSE(s.plan().solved);  // apart, the pieces block each other: the Plan panel's diagnosis
  CHECK(!s.plan().problems.empty());
}

TEST_CASE("workbench: animation on after a stuck plan says it is not solved") {
  OpenBench bench("cache_cad_tree_animation", 900, 600);
  Workbench& wb = *bench.wb;
  openSample(wb, "crate", "crate");
  PlanSession& s = *wb.planSession();
  wb.setRequired({part(wb, "cargo_large")}, true);
  s.planner().setPlannerFixed(part(wb, "lid"), true);  // the lid cannot come off: the cargo is stuck
  REQUIRE_FALSE(s.plan().solved);
  wb.setAnimation(true);
  CHECK_FALSE(wb.animationShown());
  CHECK(logged(wb, "animation view: the plan is not solved"));
  CHECK_FALSE(logged(wb, "mark a part required"));
}
