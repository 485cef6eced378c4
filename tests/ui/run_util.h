#pragma once
// Running the built `dismantle` binary from tests: exit code and captured stderr.
#include <string>

struct RunResult {
  int exitCode = -1;  // 128+signal when it crashed
  std::string out, err;
};

// Runs `command` with sh; `env` is prefixed (e.g. "XDG_CONFIG_HOME=/tmp/x").
RunResult runShell(const std::string& command, const std::string& cwd = "");
std::string dismantleBinary();
std::string readText(const std::string& path);

struct PngInfo {
  int width = 0, height = 0;
  bool ok = false;
};
PngInfo pngInfo(const std::string& path);
