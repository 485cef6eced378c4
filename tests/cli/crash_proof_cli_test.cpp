// The CLI reads Open Inventor, VRML, STEP and IGES files in the reader process too (issue 15):
// a file that makes Coin corrupt its heap and abort is one line naming the file and exit status
// 1 from every command that loads a model, not a core dump; without dismantle-read the command
// reads in process, says so once, and gives what it gives with it.
#include <doctest/doctest.h>

#include <cstdlib>

#include <algorithm>

#include "preprocess_cli_util.h"

using namespace dismantle::preprocess_cli;

namespace {
const std::string kData = DISMANTLE_TEST_DATA;

// The commands this test starts look for the reader program here (engine/io/child_reader.h).
struct ReaderProgramSetTo {
  explicit ReaderProgramSetTo(const char* path) { ::setenv("DISMANTLE_READER", path, 1); }
  ~ReaderProgramSetTo() { ::unsetenv("DISMANTLE_READER"); }
};
}  // namespace

TEST_CASE("a reader crash in info, export, preprocess and render is one clear line and exit status 1") {
  ScratchDir dir;
  const std::string bad = kData + "/fuzz_regressions/inventor_binary_heap_overflow.iv";
  for (const std::string& command :
       {"info " + quote(bad), "export " + quote(bad) + " --original -o " + quote(dir.file("out.obj")),
        "preprocess " + quote(bad) + " -o " + quote(dir.file("out.dstat")) + " --quiet",
        "render " + quote(bad) + " -o " + quote(dir.file("out.png"))}) {
    CAPTURE(command);
    const RunResult r = runDismantle(command);
    CAPTURE(r.err);
    CHECK(r.exitCode == 1);  // not 128 + SIGABRT
    CHECK(r.err.find("dismantle: " + bad + ": the Open Inventor reader (Coin3D) crashed on it") == 0);
    // What the reader printed as it died (glibc's or a sanitizer's words) is in that line, if
    // anywhere (tests/engine/io/reader_process_test.cpp), never on lines of its own.
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
}

TEST_CASE("without dismantle-read the CLI reads in process and says so once") {
  const std::string engine = quote(kData + "/iv_simpleEngine/simpleEngine.iv");
  const RunResult usual = runDismantle("info " + engine + " --json");
  const RunResult alone = [&] {
    ReaderProgramSetTo none("/nonexistent/dismantle-read");
    return runDismantle("info " + engine + " --json");
  }();
  CAPTURE(alone.err);
  REQUIRE(usual.exitCode == 0);
  CHECK(alone.exitCode == 0);
  CHECK(alone.out == usual.out);
  CHECK(alone.err.find("dismantle-read is not next to this program") != std::string::npos);
  CHECK(std::count(alone.err.begin(), alone.err.end(), '\n') == 1);
  CHECK(usual.err.empty());
}
