#include "preprocess_cli_util.h"

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <sys/wait.h>

namespace dismantle::preprocess_cli {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

ScratchDir::ScratchDir() {
  path = std::filesystem::temp_directory_path() / ("dismantle_cli_" + std::to_string(std::random_device{}()));
  std::filesystem::create_directories(path);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

RunResult runDismantle(const std::string& args) {
  ScratchDir io;
  const std::string out = io.file("out"), err = io.file("err");
  const std::string cmd = quote(DISMANTLE_BINARY) + " " + args + " >" + quote(out) + " 2>" + quote(err);
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

namespace {

void box(std::ostringstream& s, const char* name, double x0, double y0, double z0, double x1, double y1, double z1, int& base) {
  s << "o " << name << "\n";
  for (int i = 0; i < 8; ++i)
    s << "v " << (i & 1 ? x1 : x0) << ' ' << (i & 2 ? y1 : y0) << ' ' << (i & 4 ? z1 : z0) << "\n";
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) s << "f " << base + t[0] << ' ' << base + t[1] << ' ' << base + t[2] << "\n";
  base += 8;
}

}  // namespace

std::string threeBoxObj() {
  std::ostringstream s;
  int base = 1;
  box(s, "base", 0, 0, 0, 4, 4, 1, base);
  box(s, "lid", 1, 1, 1, 3, 3, 2, base);
  box(s, "peg", 5, 0, 0, 6, 1, 3, base);
  return s.str();
}

}  // namespace dismantle::preprocess_cli
