#pragma once
// How long the main loop waits before the next frame (issue 11: the workbench is no slower than
// the command line). A frame drawn through llvmpipe costs a core for several milliseconds; at 60
// per second while preprocessing runs it takes a core from the task's threads. So frames come at
// the display's pace only while something on screen moves, the user acts or a script command is
// due; while a background task runs and only its progress changes, a few per second; an idle
// window sleeps until an event (input, resize, expose) wakes it.
namespace dismantle::ui {

struct PaceState {
  bool window = false;    // a real window: its events end a wait at once
  bool busy = false;      // a background task runs (its progress is what changes)
  bool moving = false;    // an animation or the orbit benchmark: every frame differs
  bool scripted = false;  // a script command is due now, or frames are being recorded
  double sinceInput = 1e9;  // seconds since the last input event
};

struct FramePace {
  double seconds = 0;       // the wait before the next frame starts, counted from this one's start
  bool untilEvent = false;  // the wait ends early at the next window event
};

inline constexpr double kFrameSeconds = 1.0 / 60;  // the display's pace (vsync where there is one)
inline constexpr double kBusySeconds = 0.25;       // progress bars at 4 Hz
inline constexpr double kIdleSeconds = 0.5;        // an idle window still notices finished loads
// Input keeps the display's pace for a moment after it: hover highlights, tooltips, key repeat
// and ImGui's own lazily laid out windows need the frames right after an event.
inline constexpr double kInputGraceSeconds = 0.75;

FramePace framePace(const PaceState& s);

}  // namespace dismantle::ui
