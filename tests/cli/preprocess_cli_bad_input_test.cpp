// `dismantle preprocess` refuses bad input clearly (SPEC §8): a message naming the problem, a
// non-zero exit code, and no output file.
#include <doctest/doctest.h>

#include "preprocess_cli_util.h"

using namespace dismantle::preprocess_cli;
namespace fs = std::filesystem;

namespace {

void expectRefused(const std::string& args, const std::string& message, int exitCode) {
  ScratchDir dir;
  writeFile(dir.file("boxes.obj"), threeBoxObj());
  const std::string out = dir.file("out.dsi");
  std::string cmd = "preprocess " + args;
  for (auto at = cmd.find("MODEL"); at != std::string::npos; at = cmd.find("MODEL")) cmd.replace(at, 5, quote(dir.file("boxes.obj")));
  for (auto at = cmd.find("OUT"); at != std::string::npos; at = cmd.find("OUT")) cmd.replace(at, 3, quote(out));
  for (auto at = cmd.find("DIR"); at != std::string::npos; at = cmd.find("DIR")) cmd.replace(at, 3, quote(dir.path.string()));
  RunResult r = runDismantle(cmd);
  INFO(cmd);
  INFO(r.err);
  CHECK(r.exitCode == exitCode);
  CHECK(r.err.find(message) != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  CHECK(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()) == 1);  // nothing else written
}

}  // namespace

TEST_CASE("preprocess refuses bad parameters with a usage error") {
  expectRefused("MODEL -o OUT --sigma -0.1", "--sigma must be in [0, 0.5)", 2);
  expectRefused("MODEL -o OUT --sigma nan", "--sigma must be in [0, 0.5)", 2);
  expectRefused("MODEL -o OUT --res 4", "--res must be odd", 2);
  expectRefused("MODEL -o OUT --res 9", "--res must be odd and in 1..7", 2);
  expectRefused("MODEL -o OUT --stops 0", "--stops must be in 1..65535", 2);
  expectRefused("MODEL -o OUT --lambda -1", "--lambda", 2);
  expectRefused("MODEL -o OUT --crack-tolerance 0.5", "--crack-tolerance must be in [0, 0.01]", 2);
  expectRefused("MODEL -o OUT --fov 90", "--fov", 2);
  expectRefused("MODEL -o OUT --contact -1", "--contact must not be negative", 2);
  expectRefused("MODEL -o OUT --direction 1,2", "--direction expects X,Y,Z", 2);
  expectRefused("MODEL -o OUT --direction 0,0,0", "--direction must be a finite non-zero vector", 2);
  expectRefused("MODEL -o OUT --backend gpu", "--backend must be auto, cpu or cuda", 2);
  expectRefused("MODEL -o OUT --stops", "--stops needs a value", 2);
  expectRefused("MODEL -o OUT --bogus 1", "unknown option --bogus", 2);
  expectRefused("MODEL", "preprocess needs -o FILE", 2);
  expectRefused("-o OUT", "preprocess needs exactly one MODEL", 2);
}

TEST_CASE("preprocess refuses an unusable model, unknown part names and a missing backend") {
  expectRefused("DIR/missing.obj -o OUT", "missing.obj: cannot open", 1);
  expectRefused("MODEL -o OUT --fixed base --fixed nosuch", "no part named 'nosuch' (given to --fixed)", 1);
  expectRefused("MODEL -o OUT --separator lidd", "no part named 'lidd' (given to --separator)", 1);
  expectRefused("MODEL -o DIR/no/such/dir/out.dsi", "does not exist", 1);
#ifndef DISMANTLE_EXE_HAS_CUDA
  expectRefused("MODEL -o OUT --backend cuda", "this build has no cuda backend", 1);
#endif
}

#ifdef DISMANTLE_EXE_HAS_CUDA
TEST_CASE("preprocess --backend cuda runs on a device or says why it cannot") {
  // A CUDA build on a machine without a usable driver/device (CI) must refuse by name; with a
  // device the same command succeeds.
  ScratchDir dir;
  writeFile(dir.file("boxes.obj"), threeBoxObj());
  RunResult r = runDismantle("preprocess " + quote(dir.file("boxes.obj")) + " -o " + quote(dir.file("out.dsi")) + " --backend cuda");
  INFO(r.err);
  if (r.exitCode == 0) {
    CHECK(fs::exists(dir.file("out.dsi")));
  } else {
    CHECK(r.exitCode == 1);
    CHECK(r.err.find("--backend cuda is not usable") != std::string::npos);
    CHECK_FALSE(fs::exists(dir.file("out.dsi")));
  }
}
#endif

TEST_CASE("preprocess refuses an empty or malformed model file") {
  ScratchDir dir;
  writeFile(dir.file("empty.obj"), "");
  writeFile(dir.file("junk.obj"), "v 1 2\nf 1 2 9\n");
  for (const char* name : {"empty.obj", "junk.obj"}) {
    RunResult r = runDismantle("preprocess " + quote(dir.file(name)) + " -o " + quote(dir.file("out.dsi")));
    CHECK(r.exitCode == 1);
    CHECK(r.err.find(name) != std::string::npos);
    CHECK_FALSE(fs::exists(dir.file("out.dsi")));
  }
}
