#pragma once
// The free-stop strip under a dual action's stop slider (§3.4.1.2, Fig. 3.17): one cell per stop
// of the dual chain, green where the partition can turn into the secondary direction, red where
// the secondary set is not empty, dark past the nearest primary blocker.
#include <vector>

#include "engine/plan/peeling.h"

namespace dismantle::ui {

// Draws the strip right under the last item (the slider), aligned with its grab positions, and
// a tooltip naming the hovered stop and the free ranges.
void drawStopStrip(const std::vector<StopState>& stops, int chosen);

}  // namespace dismantle::ui
