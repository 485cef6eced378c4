#pragma once
// The render benchmark behind issue 5's "smooth at 500K triangles" (script: `orbit N [PATH]`):
// the camera turns once around its target in N frames, so every frame redraws the 3D view, and
// each frame is timed from the start of Workbench::frame() to a glFinish() after it presented.
// That is the whole frame's CPU and GL work (UI included; a software rasteriser like llvmpipe
// finishes its drawing only then) without the main loop's 60 Hz pacing.
#include <cstddef>
#include <string>

#include "ui/render/camera.h"
#include "ui/workbench/frame_stats.h"

namespace dismantle::ui {

class OrbitBenchmark {
 public:
  void start(int frames);
  bool running() const { return remaining_ > 0; }
  // At the start of a benchmark frame: the camera's next step (2π/N around the up axis).
  void turn(OrbitCamera& camera) const;
  // After the frame, finished: its time, what the scene drew, the 3D view's size.
  void record(double ms, std::size_t triangles, int viewWidth, int viewHeight);

  struct Result {
    FrameStats::Summary frames;
    std::size_t triangles = 0;  // drawn per frame (the most in any frame)
    int viewWidth = 0, viewHeight = 0;
  };
  Result result() const;
  // "orbit: 120 frames, 537000 triangles drawn, view 640x500: median ... ms (N fps), p90 ..."
  static std::string line(const Result& r);
  static std::string json(const Result& r, const std::string& renderer);

 private:
  int frames_ = 0, remaining_ = 0;
  FrameStats stats_;
  std::size_t triangles_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace dismantle::ui
