#pragma once
// Driving an in-process Workbench from tests: a private static-information cache per test,
// frames until background work is done, and looking for a log line.
#include <string>

#include "ui/workbench/workbench.h"

// Points $XDG_CACHE_HOME at an empty folder of the test output named `name`.
void freshCache(const std::string& name);
// Runs frames until no background task is busy (at most `seconds`), then one more.
void frameUntilIdle(dismantle::ui::Workbench& wb, int seconds = 120);
// Index of the part called `name` in the open assembly (the test knows it exists).
int part(const dismantle::ui::Workbench& wb, const std::string& name);
bool logged(const dismantle::ui::Workbench& wb, const std::string& text);
// The 3D view after a few frames (ImGui lays out lazily; the scene is rebuilt on the next frame).
dismantle::ui::Image settledView(dismantle::ui::Workbench& wb);
// Opens the model, marks `fixed` fixed (when named), preprocesses and waits; the plan session is there.
void openModel(dismantle::ui::Workbench& wb, const std::string& path, const std::string& fixed = "");
// The first run's problem (first_run.h): the press, planned, platen required, exploded; waits.
void openPressStarter(dismantle::ui::Workbench& wb);
// openModel on samples/NAME.obj.
void openSample(dismantle::ui::Workbench& wb, const std::string& name, const std::string& fixed);
