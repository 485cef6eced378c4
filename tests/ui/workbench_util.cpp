#include "workbench_util.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>

#include <doctest/doctest.h>

#include "ui_test_util.h"

void freshCache(const std::string& name) {
  const std::string dir = testOutput(name);
  std::filesystem::remove_all(dir);
  setenv("XDG_CACHE_HOME", dir.c_str(), 1);
}

void frameUntilIdle(dismantle::ui::Workbench& wb, int seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  do wb.frame();
  while (wb.busy() && std::chrono::steady_clock::now() < end);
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

void openSample(dismantle::ui::Workbench& wb, const std::string& name, const std::string& fixed) {
  wb.setAutoPreprocess(false);
  wb.openFile(DISMANTLE_SOURCE_DIR "/samples/" + name + ".obj");
  frameUntilIdle(wb);
  wb.setFixed({part(wb, fixed)}, true);
  wb.runPreprocess();
  frameUntilIdle(wb, 300);
  REQUIRE(wb.planSession() != nullptr);
}
