#include "ui/plan/stop_runs.h"

namespace dismantle::ui {

std::vector<StopRun> stopRuns(const std::vector<StopState>& stops) {
  std::vector<StopRun> out;
  for (int k = 0; k < int(stops.size()); ++k) {
    if (!out.empty() && out.back().state == stops[std::size_t(k)] && out.back().last == k - 1)
      out.back().last = k;
    else
      out.push_back({k, k, stops[std::size_t(k)]});
  }
  return out;
}

std::string freeStopsText(const std::vector<StopState>& stops) {
  std::string s;
  for (const StopRun& r : stopRuns(stops)) {
    if (r.state != StopState::Free) continue;
    s += (s.empty() ? "" : ", ") + std::to_string(r.first);
    if (r.last > r.first) s += "-" + std::to_string(r.last);
  }
  return s.empty() ? "none" : s;
}

}  // namespace dismantle::ui
