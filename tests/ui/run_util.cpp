#include "run_util.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "ui_test_util.h"

std::string dismantleBinary() { return DISMANTLE_BINARY; }

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

RunResult runShell(const std::string& command, const std::string& cwd) {
  static int counter = 0;
  // ctest runs test cases as parallel processes: the pid keeps their captures apart.
  const std::string base = testOutput("run" + std::to_string(::getpid()) + "_" + std::to_string(++counter));
  std::string full = "(" + command + ") >" + base + ".out 2>" + base + ".err";
  if (!cwd.empty()) full = "cd '" + cwd + "' && " + full;
  const int status = std::system(full.c_str());
  RunResult r;
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  else if (WIFSIGNALED(status)) r.exitCode = 128 + WTERMSIG(status);
  r.out = readText(base + ".out");
  r.err = readText(base + ".err");
  return r;
}

PngInfo pngInfo(const std::string& path) {
  // Width and height from the IHDR chunk (bytes 16..23, big endian).
  const std::string data = readText(path);
  PngInfo info;
  if (data.size() < 24 || data.compare(1, 3, "PNG") != 0) return info;
  auto be = [&](int at) {
    return (unsigned(std::uint8_t(data[at])) << 24) | (unsigned(std::uint8_t(data[at + 1])) << 16) |
           (unsigned(std::uint8_t(data[at + 2])) << 8) | unsigned(std::uint8_t(data[at + 3]));
  };
  info.width = int(be(16));
  info.height = int(be(20));
  info.ok = true;
  return info;
}
