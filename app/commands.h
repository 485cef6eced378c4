#pragma once
// The subcommands of `dismantle` (SPEC §6). Each lives in its own app/cmd_*.cpp and is listed in
// the table in main.cpp. A command returns the process exit code; it may throw
// dismantle::Error (printed, exit 1) or app::UsageError (printed with usage, exit 2).
#include <string>
#include <vector>

namespace dismantle::app {

struct Command {
  const char* name;
  const char* usage;  // one line: arguments and options
  int (*run)(const std::vector<std::string>& args);
};

const std::vector<Command>& commands();

// The bundled default sample (SPEC §1.1): what `dismantle` with no argument opens.
std::string defaultSamplePath();

}  // namespace dismantle::app
