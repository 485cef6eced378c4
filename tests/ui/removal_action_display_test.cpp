// Removal-action display (§3.4.1.2, §3.4.1.3) in the Workbench, in process (EGL), on the
// dual_bolts sample (Fig. 3.3): the free stops of a dual chain that the editor's strip and the
// 3D arrows show are exactly the stops planning accepts as designated stops; the strip is drawn
// under the stop slider; the arrows of the selected partition carry the free-stop marks; an
// extended motion is drawn as its polyline (joints and a last arrow).
#include <doctest/doctest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/plan/peeling.h"
#include "ui/plan/stop_runs.h"
#include "ui/render/gl_context.h"
#include "ui/render/png_writer.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {
const std::string kDualBolts = DISMANTLE_SOURCE_DIR "/samples/dual_bolts.obj";


// Saturated green: the free-stop sleeves (kFreeStop), not the muted group colours.
int greenPixels(const Image& img) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      n += p[1] > 140 && p[1] > p[0] + 60 && p[1] > p[2] + 60;
    }
  return n;
}

// Pixels of exactly this colour outside the 3D view (the strip is an ImGui rectangle).
int exactOutside(const Image& img, const nlohmann::json& viewport, int r, int g, int b) {
  const float vx = viewport[0], vy = viewport[1], vw = viewport[2], vh = viewport[3];
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (x >= vx && x < vx + vw && y >= vy && y < vy + vh) continue;
      const std::uint8_t* p = img.pixel(x, y);
      n += p[0] == r && p[1] == g && p[2] == b;
    }
  return n;
}
}  // namespace

TEST_CASE("dual actions: free stops in the editor strip and the 3D arrows, extended motions as polylines") {
  const std::string cache = testOutput("cache_action_display");
  std::filesystem::remove_all(cache);
  setenv("XDG_CACHE_HOME", cache.c_str(), 1);
  auto context = createHeadlessContext(1280, 720);
  Workbench wb(*context, "");
  wb.openFile(kDualBolts);
  frameUntilIdle(wb, 300);
  REQUIRE(wb.planSession() != nullptr);
  PlanSession& s = *wb.planSession();
  const Planner& planner = s.planner();
  const int stops = planner.info().params.stops;
  const int bolt = wb.partitionInFocus(part(wb, "bolt"));
  REQUIRE(bolt > 0);

  // Oracle: stop k is free iff planning accepts D(p,s)@k as the bolt's designated action.
  int duals = 0;
  std::optional<ActionKey> freeDual;
  for (const auto& st : s.actionStates(bolt)) {
    if (st.key.type != ActionType::Dual) continue;
    ++duals;
    REQUIRE(int(st.stops.size()) == stops);
    CHECK(st.stops == s.dualStops(bolt, st.key));
    bool anyFree = false;
    for (int k = 0; k < stops; ++k) {
      ProblemState state = planner.state();
      state.tree.node(bolt).designated = Designation{st.key, std::nullopt, k};
      const bool accepted = PeelingRun(planner.index(), state).evaluate(bolt).has_value();
      CHECK(accepted == (st.stops[std::size_t(k)] == StopState::Free));
      anyFree |= accepted;
    }
    CHECK(st.free.has_value() == anyFree);  // the action is free iff one of its stops is
    if (anyFree && !freeDual) freeDual = st.key;
    if (anyFree) MESSAGE("bolt: free stops " << freeStopsText(st.stops));
  }
  CHECK(duals > 0);
  REQUIRE(freeDual.has_value());
  // samples/README.md: a bolt goes up by 28..38 before it can turn: stops 43..57 with n = 255.
  const std::vector<StopState> chain = s.dualStops(bolt, *freeDual);
  CHECK(chain[50] == StopState::Free);
  CHECK(chain[10] == StopState::Blocked);       // the shank is still in the plates
  CHECK(chain[200] == StopState::Unreachable);  // past the roof
  const auto runs = stopRuns(chain);
  int marked = 0;  // runs the 3D view marks (free sleeves, blocked rails)
  for (const StopRun& r : runs) marked += r.state != StopState::Unreachable;

  // A stop blocked with every sibling in place can be free when the plan removes the bolt later
  // (once the other bolt is gone): the 3D marks follow the plan's phase, so they hold the stop
  // the plan chose.
  {
    bool found = false;
    wb.setRequired({part(wb, "bolt")}, true);
    for (const auto& st : s.actionStates(bolt)) {
      if (st.key.type != ActionType::Dual) continue;
      for (int k = 0; k < stops && !found; ++k) {
        if (st.stops[std::size_t(k)] != StopState::Blocked) continue;
        wb.designate(bolt, Designation{st.key, std::nullopt, k});
        const SequenceStep* step = s.stepOf(bolt);
        if (step && step->action.stop == k) {
          const auto later = s.dualStopsWhenRemoved(bolt, st.key);
          REQUIRE(int(later.size()) == stops);
          CHECK(later[std::size_t(k)] == StopState::Free);
          CHECK(s.dualStops(bolt, st.key)[std::size_t(k)] == StopState::Blocked);
          MESSAGE("stop " << k << ": blocked in place, free in phase " << step->phase
                          << " (free then: " << freeStopsText(later) << ")");
          found = true;
        }
        wb.undo();
      }
    }
    CHECK(found);
    wb.undo();                                               // the required mark
    CHECK(s.dualStopsWhenRemoved(bolt, *freeDual).empty());  // not in the plan now
  }

  // Designate it at stop 50: unselected, only the two arrows; selected, the free-stop marks too.
  wb.setStyle(RenderStyle::Transparent);  // the roof hides the bolt's arrows in the opaque style
  wb.designate(bolt, Designation{*freeDual, std::nullopt, 50});
  wb.clearSelection();
  const Image plain = settledView(wb);
  const auto unselected = wb.scene().overlay().counts();
  CHECK(unselected.cones == 2);
  wb.selectPartition(bolt, false);
  wb.showPanel("properties");
  const Image marks = settledView(wb);
  const auto selected = wb.scene().overlay().counts();
  CHECK(selected.cones == 2);
  CHECK(selected.tubes == unselected.tubes + std::size_t(marked));
  writePng(testOutput("dual_bolts_plain.png"), plain);
  writePng(testOutput("dual_bolts_free_stops.png"), marks);
  MESSAGE("green pixels: designated " << greenPixels(plain) << ", selected " << greenPixels(marks));
  CHECK(greenPixels(plain) == 0);
  CHECK(greenPixels(marks) > 30);

  // The editor's strip under the stop slider: its free colour appears outside the 3D view.
  const std::string window = testOutput("dual_bolts_window.png");
  wb.requestScreenshot(window);
  wb.frame();
  const auto state = nlohmann::json::parse(wb.stateJson());
  const Image full = loadPng(window);
  REQUIRE(full.width == 1280);
  const int strip = exactOutside(full, state["viewport"], 60, 205, 90);
  MESSAGE("strip pixels (free colour) in the panels: " << strip);
  CHECK(strip > 40);
  wb.clearDesignation(bolt);
  const std::string cleared = testOutput("dual_bolts_window_cleared.png");
  wb.requestScreenshot(cleared);
  wb.frame();
  CHECK(exactOutside(loadPng(cleared), state["viewport"], 60, 205, 90) == 0);  // no slider, no strip

  // An extended motion of A (not selected): its polyline, a ball at the start and each bend,
  // tubes along the legs, an arrow for the last leg.
  wb.clearSelection();
  const Image before = settledView(wb);
  const auto countsBefore = wb.scene().overlay().counts();
  const double L = wb.document().assembly->diameter;
  const int a = wb.partitionInFocus(part(wb, "A"));
  wb.setExtendedMotion(a, {Vec3(-0.3 * L, 0, 0), Vec3(0, 0, 0.4 * L), Vec3(-1, 0, 0)});
  frameUntilIdle(wb, 300);
  REQUIRE(planner.tree().node(a).extendedLegs.has_value());
  const Image polyline = settledView(wb);
  const auto countsAfter = wb.scene().overlay().counts();
  CHECK(countsAfter.spheres == countsBefore.spheres + 3);
  CHECK(countsAfter.tubes == countsBefore.tubes + 3);
  CHECK(countsAfter.cones == countsBefore.cones + 1);
  writePng(testOutput("dual_bolts_extended.png"), polyline);
  const double changed = fractionDifferent(before, polyline, 24);
  MESSAGE("pixels changed by the extended motion's polyline: " << changed);
  CHECK(changed > 0.002);
}
