#include "workbench_util.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <doctest/doctest.h>

#include "ui/workbench/first_run.h"
#include "ui_test_util.h"

void freshCache(const std::string& name) {
  const std::string dir = testOutput(name);
  std::filesystem::remove_all(dir);
  setenv("XDG_CACHE_HOME", dir.c_str(), 1);
}

void frameUntilIdle(dismantle::ui::Workbench& wb, int seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  do {
    wb.frame();
    // A frame on the software renderer takes a core from the task it waits for (issue 21: AS1
    // preprocessed in 16 s between frames, 2 s alone): the workbench too draws slowly meanwhile.
    if (wb.busy()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  } while (wb.busy() && std::chrono::steady_clock::now() < end);
  wb.frame();
}

dismantle::ui::Image settledView(dismantle::ui::Workbench& wb) {
  for (int i = 0; i < 3; ++i) wb.frame();
  return wb.scene().target().read();
}

bool logged(const dismantle::ui::Workbench& wb, const std::string& text) {
  for (const auto& e : wb.logEntries())
    if (e.text.find(text) != std::string::npos) return true;
  return false;
}

int part(const dismantle::ui::Workbench& wb, const std::string& name) {
  return *wb.document().assembly->findPart(name);
}

void openModel(dismantle::ui::Workbench& wb, const std::string& path, const std::string& fixed) {
  wb.setAutoPreprocess(false);
  wb.openFile(path);
  frameUntilIdle(wb);
  if (!fixed.empty()) wb.setFixed({part(wb, fixed)}, true);
  wb.runPreprocess();
  frameUntilIdle(wb, 300);
  REQUIRE(wb.planSession() != nullptr);
}

void openPressStarter(dismantle::ui::Workbench& wb) {
  wb.openFile(DISMANTLE_SOURCE_DIR "/samples/press.obj", dismantle::ui::pressStarter());
  frameUntilIdle(wb);
}

void openSample(dismantle::ui::Workbench& wb, const std::string& name, const std::string& fixed) {
  openModel(wb, DISMANTLE_SOURCE_DIR "/samples/" + name + ".obj", fixed);
}
