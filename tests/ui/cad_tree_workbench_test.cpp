// Issue 21 in the workbench (in process, EGL): AS1 opens with the file's subassemblies as named
// partitions (a window screenshot of the tree is written for a look), requiring l-bracket_1 plans
// with the stuck ones dissolved and says so in the log; the vise's first plans move more than one
// block and Flatten on a partition of parts says why it does nothing; `animation on` after a
// stuck plan says the plan is not solved, not "mark a part required".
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


TEST_CASE("workbench: AS1's partition tree is the file's, by name; l-bracket_1 plans with the stuck ones dissolved") {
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

TEST_CASE("workbench: the vise's first plans are not one block; Flatten on a partition of parts says why not") {
  OpenBench bench("cache_cad_tree_vise", 900, 600);
  Workbench& wb = *bench.wb;
  openModel(wb, DISMANTLE_TEST_DATA "/iv_vise/vise.iv");
  PlanSession& s = *wb.planSession();
  const PartitionTree& t = s.planner().tree();
  CHECK(t.node(PartitionTree::kRoot).children.size() > 1);  // not one auto-fused block
  // A first plan for a part takes it out without taking the whole vise along.
  wb.setRequired({0}, true);
  const PlanResult& plan = s.plan();
  CHECK(plan.solved);
  std::size_t moved = 0;
  for (const SequenceStep& st : plan.sequence) moved += s.planner().tree().node(st.partition).parts.size();
  MESSAGE("vise: " << wb.document().partCount() << " parts, part 0 planned in " << plan.sequence.size()
                   << " steps moving " << moved << " parts");
  CHECK(moved < std::size_t(wb.document().partCount()));
  // Flatten on a partition whose children are parts changes nothing: the log says so.
  int inner = -1;
  for (const PartitionNode& n : s.planner().tree().nodes())
    if (n.alive && n.id != PartitionTree::kRoot && !s.planner().tree().isLeaf(n.id)) inner = n.id;
  if (inner < 0) {
    s.planner().fuse({s.planner().tree().leafOf(1), s.planner().tree().leafOf(2)});
    inner = int(s.planner().tree().nodes().size()) - 1;
  }
  const std::uint64_t edits = wb.planEdits();
  wb.flattenPartition(inner);
  CHECK(wb.planEdits() == edits);
  CHECK(logged(wb, "holds only parts already, nothing to flatten; Collapse releases them into its parent"));
  wb.collapsePartition(inner);
  CHECK_FALSE(s.planner().tree().valid(inner));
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
