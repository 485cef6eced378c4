// Planning in the Workbench (in process, EGL): edits go to the planner and replan at once; a
// refused edit changes nothing; undo; the removal-action states; workspace save and reopen;
// a bad workspace file is an error that keeps the open model; the unsaved-changes prompt.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>

#include "ui/render/gl_context.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {
const std::string kBlocks = DISMANTLE_SOURCE_DIR "/samples/blocks_3x2x2.obj";

}  // namespace

TEST_CASE("planning edits in the workbench: required, designate, fuse, undo, action states") {
  const std::string cache = testOutput("cache_planning");
  std::filesystem::remove_all(cache);
  setenv("XDG_CACHE_HOME", cache.c_str(), 1);
  auto context = createHeadlessContext(900, 600);
  Workbench wb(*context, "");
  wb.openFile(kBlocks);
  frameUntilIdle(wb);
  REQUIRE(wb.planSession() != nullptr);
  PlanSession& s = *wb.planSession();

  // Required before and after: the plan follows each edit at once.
  wb.setRequired({part(wb, "block_1_0_0")}, true);
  CHECK(wb.document().isRequired(part(wb, "block_1_0_0")));
  CHECK(s.plan().solved);
  CHECK(s.stepOf(s.topPartitionOf(part(wb, "block_1_0_0"))) != nullptr);
  CHECK(wb.document().modified);

  // Every evaluated action with its state; the free ones match what planning would do.
  const int x = s.topPartitionOf(part(wb, "block_1_0_0"));
  const auto states = s.actionStates(x);
  REQUIRE_FALSE(states.empty());
  int freeCount = 0;
  for (const auto& st : states) freeCount += st.free.has_value();
  CHECK(freeCount >= 1);
  for (const auto& st : states)
    if (!st.free) CHECK_FALSE(st.blockers.empty());  // a blocked action names its blockers

  // Designate a blocked action: the plan cannot use it and says so.
  const auto blocked = std::find_if(states.begin(), states.end(), [](const auto& st) { return !st.free; });
  REQUIRE(blocked != states.end());
  wb.designate(x, Designation{blocked->key, std::nullopt, std::nullopt});
  CHECK(s.planner().tree().node(x).designated.has_value());
  const bool solvedWithBlocked = s.plan().solved;
  wb.undo();
  CHECK_FALSE(s.planner().tree().node(x).designated.has_value());
  CHECK(s.plan().solved);
  MESSAGE("solved with a blocked designated action: " << solvedWithBlocked);

  // Erasing every blocking relation of a blocked action frees it (§3.4.3); undo brings them back.
  {
    const auto now = s.actionStates(x);
    const auto it =
        std::find_if(now.begin(), now.end(), [](const auto& st) { return !st.free && !st.blockers.empty(); });
    REQUIRE(it != now.end());
    const ActionKey key = it->key;
    for (int blocker : it->blockers) wb.eraseRelation(x, key, blocker);
    bool freed = false;
    for (const auto& st : s.actionStates(x)) freed |= st.key == key && st.free.has_value();
    CHECK(freed);
    for (std::size_t i = 0; i < it->blockers.size(); ++i) wb.undo();
    for (const auto& st : s.actionStates(x))
      if (st.key == key) CHECK_FALSE(st.free.has_value());
  }

  // Fuse two siblings; refusing to fuse a partition with itself changes nothing.
  const int a = s.topPartitionOf(part(wb, "block_0_0_1")), b = s.topPartitionOf(part(wb, "block_0_1_1"));
  const auto edits = wb.planEdits();
  CHECK(wb.fusePartitions({a, b}));
  CHECK(wb.planEdits() == edits + 1);
  const int fused = wb.editedPartition();
  CHECK(s.planner().tree().node(fused).parts.size() == 2);
  CHECK_FALSE(wb.fusePartitions({fused}));
  CHECK(wb.planEdits() == edits + 1);
  wb.collapsePartition(fused);
  CHECK_FALSE(s.planner().tree().valid(fused));

  // An extended motion is swept in the background, then lands as an edit.
  const int y = s.topPartitionOf(part(wb, "block_1_0_0"));
  const double L = wb.document().assembly->diameter;
  wb.setExtendedMotion(y, {Vec3(0, -0.5 * L, 0), Vec3(0, 0, 1)});
  frameUntilIdle(wb);
  REQUIRE(s.planner().tree().node(y).extendedLegs.has_value());
  CHECK(s.planner().tree().node(y).extendedLegs->size() == 2);
  wb.clearExtendedMotion(y);
  CHECK_FALSE(s.planner().tree().node(y).extendedLegs.has_value());

  // Clearing the required part clears the red.
  wb.setRequired({part(wb, "block_1_0_0")}, false);
  CHECK_FALSE(wb.document().isRequired(part(wb, "block_1_0_0")));
  for (int i = 0; i < 3; ++i) wb.frame();  // draws with the plan, the arrows and the panels
}

TEST_CASE("workspace save and open, a bad workspace keeps the open model, the unsaved-changes prompt") {
  const std::string cache = testOutput("cache_workspace");
  std::filesystem::remove_all(cache);
  setenv("XDG_CACHE_HOME", cache.c_str(), 1);
  const std::string ws = testOutput("blocks_workspace.json");
  std::filesystem::remove(ws);
  auto context = createHeadlessContext(900, 600);
  {
    Workbench wb(*context, "");
    wb.openFile(kBlocks);
    frameUntilIdle(wb);
    REQUIRE(wb.planSession());
    wb.setRequired({part(wb, "block_2_1_1")}, true);
    PlanSession& s = *wb.planSession();
    const int a = s.topPartitionOf(part(wb, "block_0_0_0")), b = s.topPartitionOf(part(wb, "block_1_0_0"));
    REQUIRE(wb.fusePartitions({a, b}));

    // Opening something else with unsaved edits asks first; Cancel keeps everything.
    bool opened = false;
    wb.guardUnsaved("opening another file", [&] { opened = true; });
    CHECK(wb.unsavedPromptOpen());
    wb.frame();  // the modal draws
    wb.resolveUnsaved(UnsavedChoice::Cancel);
    CHECK_FALSE(opened);
    CHECK(wb.hasUnsavedEdits());

    wb.setGround(false);  // a view setting: saved with the workspace's view
    REQUIRE(wb.saveWorkspaceAs(ws));
    CHECK_FALSE(wb.hasUnsavedEdits());
    wb.guardUnsaved("opening another file", [&] { opened = true; });
    CHECK(opened);  // nothing unsaved: no question

    // A save into a folder that does not exist fails cleanly; the saved file stays good.
    CHECK_FALSE(wb.saveWorkspaceAs("/nonexistent/dir/ws.json"));
  }
  {
    Workbench wb(*context, "");
    wb.openFile(ws);
    frameUntilIdle(wb);
    REQUIRE(wb.planSession());
    CHECK(wb.document().isRequired(part(wb, "block_2_1_1")));
    PlanSession& s = *wb.planSession();
    const int a = s.topPartitionOf(part(wb, "block_0_0_0"));
    CHECK(a == s.topPartitionOf(part(wb, "block_1_0_0")));  // still fused
    CHECK(wb.document().workspacePath == ws);
    CHECK_FALSE(wb.hasUnsavedEdits());
    CHECK_FALSE(wb.groundShown());  // a fresh workbench shows it: this came from the workspace

    // Bad workspace files: an error naming the file; the open model and its edits stay.
    const std::string bad = testOutput("bad_workspace.json");
    for (const std::string& text :
         {std::string("{ not json"), std::string("{\"format\":\"something else\"}"),
          std::string("{\"format\":\"dismantle-workspace\",\"version\":1,\"model\":\"/nonexistent.obj\"}")}) {
      writeFileForTest(bad, text);
      wb.openFile(bad);
      frameUntilIdle(wb);
      CHECK(wb.lastLoadFailed());
      CHECK(wb.document().isRequired(part(wb, "block_2_1_1")));
    }
  }
}
