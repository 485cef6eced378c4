#pragma once
// Frame-time recording for `frame-stats start|stop` in scripts (issue 5: is the workbench still
// interactive while preprocessing runs?). A frame's time is the wall time from one frame's start
// to the next one's, so it includes everything the main loop waits for (locks, uploads, the GL
// driver), not only the work inside frame(). Frames are tagged with whether a background task
// was running, so the two cases can be told apart.
#include <cstddef>
#include <string>
#include <vector>

namespace dismantle::ui {

class FrameStats {
 public:
  struct Summary {
    std::size_t frames = 0;
    double medianMs = 0, p90Ms = 0, maxMs = 0;
  };
  void start();
  void stop() { recording_ = false; }
  bool recording() const { return recording_; }
  // Called once per frame at its start with the time since the previous frame's start.
  void record(double intervalMs, bool busy);
  Summary all() const { return summarize(false); }
  Summary whileBusy() const { return summarize(true); }
  // One line: "N frames: median X ms, p90 Y ms, max Z ms".
  static std::string line(const Summary& s);
  // {"all": {...}, "while_busy": {...}} with frames, median_ms, p90_ms, max_ms.
  std::string json() const;

 private:
  Summary summarize(bool busyOnly) const;
  bool recording_ = false;
  std::vector<double> ms_;
  std::vector<char> busy_;
};

}  // namespace dismantle::ui
