#include "ui/workbench/frame_pacer.h"

namespace dismantle::ui {

FramePace framePace(const PaceState& s) {
  const bool lively = s.moving || s.scripted || s.sinceInput < kInputGraceSeconds;
  if (!s.window) {
    // Headless: nothing waits for events. Idle runs (scripts, screenshots) go flat out; a task
    // that runs keeps the cores unless a script command is due.
    if (!s.busy) return {0, false};
    return {lively ? kFrameSeconds : kBusySeconds, false};
  }
  if (lively) return {kFrameSeconds, false};
  return {s.busy ? kBusySeconds : kIdleSeconds, true};
}

}  // namespace dismantle::ui
