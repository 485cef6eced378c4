#pragma once
// The stops of a dual chain grouped into runs of equal state (§3.3.5.3, Fig. 3.17), so the
// removal-action editor's strip and the 3D free-stop marks draw a few spans, not 255 cells.
#include <string>
#include <vector>

#include "engine/plan/peeling.h"

namespace dismantle::ui {

struct StopRun {
  int first = 0, last = 0;  // inclusive
  StopState state = StopState::Unreachable;
};

std::vector<StopRun> stopRuns(const std::vector<StopState>& stops);
// "43-57, 60" (the free stops), or "none".
std::string freeStopsText(const std::vector<StopState>& stops);

}  // namespace dismantle::ui
