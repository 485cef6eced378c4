// `--max-memory` (issue 15): any command takes it; preprocessing past it stops with the part-group
// pair named, exit status 1, and no output file; a bad size is a usage error.
#include <doctest/doctest.h>

#include "preprocess_cli_util.h"

using namespace dismantle::preprocess_cli;
namespace fs = std::filesystem;

TEST_CASE("preprocess --max-memory: over the limit it stops naming the part groups, under it it runs") {
  ScratchDir dir;
  const std::string model = quote(std::string(DISMANTLE_SOURCE_DIR) + "/samples/press.obj");
  const std::string out = dir.file("press.dsi");
  // Less than the process holds once the model is loaded: the first batch of obstacles is refused.
  RunResult r = runDismantle("preprocess " + model + " -o " + quote(out) + " --max-memory 20M");
  INFO(r.err);
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("more than the memory limit of 20 MiB") != std::string::npos);
  CHECK(r.err.find("the C-space of part group '") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  r = runDismantle("preprocess " + model + " --max-memory=4G -o " + quote(out) + " --quiet");
  CHECK(r.exitCode == 0);
  CHECK(fs::exists(out));
}

TEST_CASE("a --max-memory that is no size is a usage error") {
  RunResult r = runDismantle("info x.obj --max-memory lots");
  CHECK(r.exitCode == 2);
  CHECK(r.err.find("--max-memory: 'lots' is not a memory size") != std::string::npos);
  CHECK(runDismantle("info x.obj --max-memory").exitCode == 2);
}
