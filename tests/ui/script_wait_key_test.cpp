// wait-key waits for the keyboard itself: a shortcut run by the script (key T) or nothing at all
// does not end it; it fails after its time with a clear message, and names an unknown key at once.
// (tests/ui_keys sends real key events under Xvfb and sees it end.)
#include <doctest/doctest.h>

#include <chrono>

#include "ui/render/gl_context.h"
#include "ui/workbench/script.h"
#include "ui/workbench/workbench.h"
#include "workbench_util.h"

using namespace dismantle::ui;

namespace {
// Runs the script to its end (at most `seconds`); returns how long that took.
double runScript(Workbench& wb, const std::string& text, double seconds = 20) {
  wb.setScript(std::make_unique<ScriptRunner>("keys.txt", parseScriptText(text, "keys.txt")));
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  while (!wb.scriptFinished() && elapsed() < seconds) wb.frame();
  return elapsed();
}
}  // namespace

TEST_CASE("wait-key fails in time without a key press, and the script's own key T does not count") {
  auto context = createHeadlessContext(640, 480);
  {
    Workbench wb(*context, "");  // one Workbench at a time (one ImGui context)
    const double took = runScript(wb, "key T\nwait-key T 0.5\nstyle opaque\n");
    CHECK(wb.scriptFinished());
    CHECK(wb.scriptFailed());
    CHECK(took >= 0.5);
    CHECK(took < 10);
    CHECK(logged(wb, "keys.txt: line 2: wait-key T: the key was not pressed in time"));
    CHECK(wb.style() == RenderStyle::Transparent);  // key T ran; the line after wait-key did not
    CHECK(wb.keyboardShortcutCount() == 0);
  }
  Workbench other(*context, "");
  runScript(other, "wait-key NoSuchKey 30\n", 5);
  CHECK(other.scriptFailed());
  CHECK(logged(other, "wait-key: no shortcut 'NoSuchKey'"));
}
