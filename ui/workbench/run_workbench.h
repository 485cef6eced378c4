#pragma once
// Entry points for app/: the workbench (windowed, or headless when there is no display) and the
// headless view renderer behind `dismantle render`.
#include <string>

namespace dismantle::ui {

struct WorkbenchOptions {
  std::string model;       // opened at start (the app passes the bundled sample when none given)
  std::string script;      // --script FILE
  std::string screenshot;  // --screenshot OUT.png: first complete frame, then exit
  bool headless = false;   // never try a window (tests, CI)
  bool firstRun = false;   // `model` is the bundled press: open it planned (first_run.h)
  // Where the no-display fallback writes its picture when no --screenshot was given.
  std::string fallbackScreenshot = "dismantle-sample.png";
  int width = 0, height = 0;  // 0: remembered window size (windowed) or 1600×960 (headless)
};

// Returns the process exit code: 0, or 1 when the model, the script or a screenshot failed.
// Throws dismantle::Error for a bad script file (before any window opens).
int runWorkbench(const WorkbenchOptions& options);

}  // namespace dismantle::ui
