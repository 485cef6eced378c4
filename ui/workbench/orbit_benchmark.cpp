#include "ui/workbench/orbit_benchmark.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace dismantle::ui {

void OrbitBenchmark::start(int frames) {
  frames_ = remaining_ = std::max(frames, 1);
  stats_ = FrameStats{};
  stats_.start();
  triangles_ = 0;
}

void OrbitBenchmark::turn(OrbitCamera& camera) const {
  constexpr float kTau = 6.28318530718f;
  camera.yaw += kTau / float(frames_);
}

void OrbitBenchmark::record(double ms, std::size_t triangles, int viewWidth, int viewHeight) {
  if (remaining_ <= 0) return;
  stats_.record(ms, false);
  triangles_ = std::max(triangles_, triangles);
  width_ = viewWidth, height_ = viewHeight;
  if (--remaining_ == 0) stats_.stop();
}

OrbitBenchmark::Result OrbitBenchmark::result() const { return {stats_.all(), triangles_, width_, height_}; }

std::string OrbitBenchmark::line(const Result& r) {
  char text[240];
  std::snprintf(text, sizeof text, "orbit: %zu triangles drawn per frame, view %dx%d, %s (%.1f fps at the median)",
                r.triangles, r.viewWidth, r.viewHeight, FrameStats::line(r.frames).c_str(),
                r.frames.medianMs > 0 ? 1000.0 / r.frames.medianMs : 0.0);
  return text;
}

std::string OrbitBenchmark::json(const Result& r, const std::string& renderer) {
  return nlohmann::json{
      {"frames", r.frames.frames}, {"median_ms", r.frames.medianMs}, {"p90_ms", r.frames.p90Ms},
      {"max_ms", r.frames.maxMs},  {"triangles_drawn", r.triangles}, {"view", {r.viewWidth, r.viewHeight}},
      {"renderer", renderer}}
      .dump(2);
}

}  // namespace dismantle::ui
