// The focus partition (thesis §4.2.2) in the Workbench, in process (EGL): entering a fused
// partition makes its children the working set (what the view shows, what clicks select, what
// the Plan panel lists), the rest of the assembly becomes context as the rendering style says,
// stepping to the parent goes back to the same picture, and an edit that deletes the focus falls
// back to the nearest surviving ancestor.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "ui/plan/focus.h"
#include "ui/render/gl_context.h"
#include "ui/render/png_writer.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {
const std::string kBlocks = DISMANTLE_SOURCE_DIR "/samples/blocks_3x2x2.obj";


std::set<std::string> names(const nlohmann::json& a) { return {a.begin(), a.end()}; }

// The 3D view as the last frame drew it (a few frames, so the scene and the layout settle).
}  // namespace

TEST_CASE("focus: enter a partition, its children are the working set, step to the parent") {
  const std::string cache = testOutput("cache_focus");
  std::filesystem::remove_all(cache);
  setenv("XDG_CACHE_HOME", cache.c_str(), 1);
  auto context = createHeadlessContext(900, 600);
  Workbench wb(*context, "");
  wb.openFile(kBlocks);
  frameUntilIdle(wb);
  REQUIRE(wb.planSession() != nullptr);
  PlanSession& s = *wb.planSession();
  const PartitionTree& t = s.planner().tree();
  CHECK(wb.focusPartition() == PartitionTree::kRoot);

  // F = four blocks of the bottom layer, and inside it G = two of them: F's children are G and
  // two parts.
  const std::vector<std::string> fParts = {"block_0_0_0", "block_1_0_0", "block_0_1_0", "block_1_1_0"};
  std::vector<int> ids;
  for (const auto& n : fParts) ids.push_back(wb.partitionInFocus(part(wb, n)));
  REQUIRE(wb.fusePartitions(ids));
  const int f = wb.editedPartition();
  REQUIRE(wb.fusePartitions({t.leafOf(part(wb, "block_0_0_0")), t.leafOf(part(wb, "block_1_0_0"))}));
  const int g = wb.editedPartition();
  REQUIRE(t.node(g).parent == f);
  wb.setRequired({part(wb, "block_0_1_0")}, true);
  wb.clearSelection();
  const Image whole = settledView(wb);

  // A part cannot be focused (no children); the focus stays.
  CHECK_FALSE(wb.setFocus(t.leafOf(part(wb, "block_2_0_0"))));
  CHECK(wb.focusPartition() == PartitionTree::kRoot);

  // Enter F with the shortcut, as the user would: select it, press Enter.
  wb.selectPartition(f, false);
  REQUIRE(wb.runShortcut("Enter"));
  CHECK(wb.focusPartition() == f);
  CHECK(wb.focusPath() == std::vector<int>{PartitionTree::kRoot, f});
  CHECK(wb.selection().empty());  // the selection belonged to the previous working set
  const Image focused = settledView(wb);
  writePng(testOutput("focus_blocks_in.png"), focused);
  auto state = nlohmann::json::parse(wb.stateJson());
  std::set<std::string> children;
  for (int c : t.node(f).children) children.insert(s.label(c));
  CHECK(names(state["working_set"]) == children);
  CHECK(state["working_set"].size() == 3);
  CHECK(names(state["shown_parts"]) == std::set<std::string>(fParts.begin(), fParts.end()));
  CHECK(state["ghost_parts"].size() == 8);  // opaque style: the rest is a dimmed context
  CHECK(state["hidden_parts"].empty());
  CHECK(state["focus_path"].size() == 2);

  // Clicks select the focus's children: G for its parts, nothing outside the focus.
  CHECK(wb.partitionInFocus(part(wb, "block_1_0_0")) == g);
  CHECK(wb.partitionInFocus(part(wb, "block_1_1_0")) == t.leafOf(part(wb, "block_1_1_0")));
  CHECK(wb.partitionInFocus(part(wb, "block_2_1_1")) == -1);
  wb.selectPart(part(wb, "block_0_0_0"), false);
  CHECK(wb.selectedPartitions() == std::vector<int>{g});
  wb.clearSelection();

  // Context parts are not picked: a click on a ghost goes through to the background.
  {
    const Image img = settledView(wb);
    int pickedContext = 0, pickedFocus = 0;
    for (int y = 4; y < img.height; y += 20)
      for (int x = 4; x < img.width; x += 20) {
        const auto hit = wb.scene().pick(wb.camera(), img.width, img.height, x, y);
        if (!hit) continue;
        (wb.partitionInFocus(*hit) < 0 ? pickedContext : pickedFocus)++;
      }
    CHECK(pickedFocus > 0);
    CHECK(pickedContext == 0);
  }

  // The picture changed (context dimmed, view framed on F); the plan's steps inside the focus
  // are those of F's subtree.
  const double changed = fractionDifferent(whole, focused, 24);
  MESSAGE("pixels changed by entering the focus: " << changed);
  CHECK(changed > 0.05);
  for (const auto& step : state["plan"]["focus_sequence"]) {
    bool inside = false;
    for (const SequenceStep& st : s.plan().sequence)
      if (s.label(st.partition) == step.get<std::string>()) inside = insideFocus(t, f, st.partition);
    CHECK(inside);
  }
  CHECK_FALSE(state["plan"]["focus_sequence"].empty());  // the required block is inside F

  // Transparent style hides the context; involved keeps only the path's parts as ghosts.
  wb.setStyle(RenderStyle::Transparent);
  wb.frame();
  state = nlohmann::json::parse(wb.stateJson());
  CHECK(state["hidden_parts"].size() == 8);
  CHECK(state["ghost_parts"].empty());
  wb.setStyle(RenderStyle::Involved);
  wb.frame();
  state = nlohmann::json::parse(wb.stateJson());
  {
    std::set<std::string> involvedContext;
    const std::vector<char> involved = s.involvedParts();
    for (int p = 0; p < int(involved.size()); ++p)
      if (involved[std::size_t(p)] && wb.partitionInFocus(p) < 0) involvedContext.insert(wb.document().partName(p));
    CHECK(names(state["ghost_parts"]) == involvedContext);
    CHECK(state["ghost_parts"].size() + state["hidden_parts"].size() == 8);
  }
  wb.setStyle(RenderStyle::Opaque);

  // Deeper: G, then back out with Backspace and Alt+Up; each step selects the partition left.
  REQUIRE(wb.setFocus(g));
  CHECK(wb.focusPath() == std::vector<int>{PartitionTree::kRoot, f, g});
  REQUIRE(wb.runShortcut("Backspace"));
  CHECK(wb.focusPartition() == f);
  CHECK(wb.selectedPartitions() == std::vector<int>{g});
  REQUIRE(wb.runShortcut("Alt+Up"));
  CHECK(wb.focusPartition() == PartitionTree::kRoot);
  CHECK(wb.selectedPartitions() == std::vector<int>{f});
  wb.clearSelection();
  const Image back = settledView(wb);
  MESSAGE("pixels that differ after stepping back to P0: " << fractionDifferent(whole, back, 8));
  CHECK(fractionDifferent(whole, back, 8) < 0.002);  // the same picture as before entering

  // Saved while inside G (reopened at the end).
  REQUIRE(wb.setFocus(g));
  const std::string ws = testOutput("focus_workspace.json");
  REQUIRE(wb.saveWorkspaceAs(ws));
  REQUIRE(wb.setFocus(PartitionTree::kRoot));

  // Collapsing the focus (an edit elsewhere could do it too) falls back to its parent.
  REQUIRE(wb.setFocus(f));
  REQUIRE(wb.setFocus(g));
  wb.collapsePartition(g);
  CHECK(wb.focusPartition() == f);
  wb.undo();  // G is back; the focus stays where it fell
  CHECK(wb.focusPartition() == f);
  wb.undo();  // the required mark goes; F stays
  wb.undo();  // un-fuses G
  wb.undo();  // un-fuses F: the focus is gone, back to P0
  CHECK(wb.focusPartition() == PartitionTree::kRoot);
  CHECK(nlohmann::json::parse(wb.stateJson())["ghost_parts"].empty());

  // A saved workspace remembers the focus: reopening it enters the same partition.
  wb.openFile(ws);
  frameUntilIdle(wb);
  REQUIRE(wb.planSession() != nullptr);
  CHECK(wb.focusPath() == std::vector<int>{PartitionTree::kRoot, f, g});
  CHECK(nlohmann::json::parse(wb.stateJson())["shown_parts"].size() == 2);
}
