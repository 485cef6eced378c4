// libFuzzer target: the workbench's settings file. A broken file is never an error there (the
// defaults are used), so nothing at all may escape loadSettings.
#include <cstdlib>
#include <exception>

#include "fuzz_input.h"
#include "ui/workbench/settings.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = dismantle::fuzz::inputFile(data, size, ".json");
  try {
    const dismantle::ui::Settings s = dismantle::ui::loadSettings(path);
    if (s.recentFiles.size() > 10) std::abort();  // the documented bound
  } catch (const std::exception&) {
    std::abort();
  }
  return 0;
}
