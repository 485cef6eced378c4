// Frame pacing (frame_pacer.h, issue 11): frames at the display's pace only while something
// moves, the user acts or a script command is due; a few per second while a task runs alone.
#include <doctest/doctest.h>

#include "ui/workbench/frame_pacer.h"

using namespace dismantle::ui;

namespace {

PaceState windowed(bool busy, double sinceInput) {
  PaceState s;
  s.window = true;
  s.busy = busy;
  s.sinceInput = sinceInput;
  return s;
}

}  // namespace

TEST_CASE("a window running a task with no input draws a few frames per second and wakes on events") {
  const FramePace p = framePace(windowed(true, 5.0));
  CHECK(p.seconds == doctest::Approx(kBusySeconds));
  CHECK(p.untilEvent);
  CHECK(kBusySeconds >= 0.2);  // at most 5 frames per second: the task keeps its cores
}

TEST_CASE("input, motion or a due script command keep the display's pace") {
  CHECK(framePace(windowed(true, 0.1)).seconds == doctest::Approx(kFrameSeconds));
  CHECK(framePace(windowed(false, 0.1)).seconds == doctest::Approx(kFrameSeconds));
  CHECK_FALSE(framePace(windowed(true, 0.1)).untilEvent);
  PaceState moving = windowed(true, 9.0);
  moving.moving = true;
  CHECK(framePace(moving).seconds == doctest::Approx(kFrameSeconds));
  PaceState scripted = windowed(true, 9.0);
  scripted.scripted = true;
  CHECK(framePace(scripted).seconds == doctest::Approx(kFrameSeconds));
  // The grace after input ends: back to the slow pace.
  CHECK(framePace(windowed(true, kInputGraceSeconds + 0.01)).seconds == doctest::Approx(kBusySeconds));
}

TEST_CASE("an idle window sleeps until an event, longer than while a task runs") {
  const FramePace p = framePace(windowed(false, 5.0));
  CHECK(p.untilEvent);
  CHECK(p.seconds == doctest::Approx(kIdleSeconds));
  CHECK(kIdleSeconds > kBusySeconds);
}

TEST_CASE("headless: idle runs go flat out, a task waited on gets the cores, a due command the display pace") {
  PaceState s;  // no window
  CHECK(framePace(s).seconds == 0);
  s.busy = true;
  CHECK(framePace(s).seconds == doctest::Approx(kBusySeconds));
  CHECK_FALSE(framePace(s).untilEvent);  // nothing could wake it
  s.scripted = true;
  CHECK(framePace(s).seconds == doctest::Approx(kFrameSeconds));
}
