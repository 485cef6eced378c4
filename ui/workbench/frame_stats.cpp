#include "ui/workbench/frame_stats.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace dismantle::ui {

void FrameStats::start() {
  ms_.clear();
  busy_.clear();
  recording_ = true;
}

void FrameStats::record(double intervalMs, bool busy) {
  if (!recording_) return;
  ms_.push_back(intervalMs);
  busy_.push_back(busy);
}

FrameStats::Summary FrameStats::summarize(bool busyOnly) const {
  std::vector<double> v;
  for (std::size_t i = 0; i < ms_.size(); ++i)
    if (!busyOnly || busy_[i]) v.push_back(ms_[i]);
  Summary s;
  s.frames = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  // Nearest-rank percentiles: the value below which that share of frames lie.
  auto rank = [&](double q) { return v[std::min(v.size() - 1, std::size_t(q * double(v.size())))]; };
  s.medianMs = rank(0.5);
  s.p90Ms = rank(0.9);
  s.maxMs = v.back();
  return s;
}

std::string FrameStats::line(const Summary& s) {
  char text[160];
  std::snprintf(text, sizeof text, "%zu frames: median %.1f ms, p90 %.1f ms, max %.1f ms", s.frames, s.medianMs,
                s.p90Ms, s.maxMs);
  return text;
}

std::string FrameStats::json() const {
  auto one = [](const Summary& s) {
    return nlohmann::json{{"frames", s.frames}, {"median_ms", s.medianMs}, {"p90_ms", s.p90Ms}, {"max_ms", s.maxMs}};
  };
  return nlohmann::json{{"all", one(all())}, {"while_busy", one(whileBusy())}}.dump(2);
}

}  // namespace dismantle::ui
