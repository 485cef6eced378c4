#pragma once
// Helpers for the CLI tests of preprocess / blocking / export (this helper's files are named
// preprocess_cli_*; other CLI tests live beside them in the same executable).
#include <filesystem>
#include <string>

namespace dismantle::preprocess_cli {

struct RunResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

// Runs `dismantle ARGS` (ARGS already shell-quoted where needed) and captures everything.
RunResult runDismantle(const std::string& args);

std::string quote(const std::string& s);  // for the shell
std::string readFile(const std::filesystem::path& p);
void writeFile(const std::filesystem::path& p, const std::string& text);

// A fresh directory, removed afterwards.
struct ScratchDir {
  std::filesystem::path path;
  ScratchDir();
  ~ScratchDir();
  std::string file(const std::string& name) const { return (path / name).string(); }
};

// A small OBJ: a base plate, a lid on it and a peg beside it (three parts, boxes).
std::string threeBoxObj();

}  // namespace dismantle::preprocess_cli
