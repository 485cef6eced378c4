// Crash-proof opening (issue 15): a file that makes Coin's own parser corrupt memory and abort
// becomes an InputError naming the file and the crash, and this process goes on (it reads the
// next file as usual); a clean refusal in the child keeps its message; Cancel kills the child.
// (crash_proof_load_test.cpp: what the child reads is what loadAssembly reads.)
#include <doctest/doctest.h>

#include <sys/wait.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/task.h"
#include "engine/io/child_reader.h"
#include "engine/io/load.h"
#include "test_effort.h"

using namespace dismantle;

namespace {
const std::string kData = DISMANTLE_TEST_DATA;
}

TEST_CASE("a reader that crashes in the child is an InputError, and the process goes on") {
  const std::string bad = kData + "/fuzz_regressions/inventor_binary_heap_overflow.iv";
  try {
    loadAssemblyCrashProof(bad);
    FAIL("the crashing file loaded");
  } catch (const InputError& e) {
    CHECK(e.file() == bad);
    CHECK(e.problem().find("the Open Inventor reader (Coin3D) crashed on it") != std::string::npos);
  }
  // Still here: the next file opens as usual.
  const Assembly vise = loadAssemblyCrashProof(kData + "/iv_vise/vise.iv");
  CHECK(vise.parts.size() == loadAssembly(kData + "/iv_vise/vise.iv").parts.size());
}

TEST_CASE("the child's clean refusal keeps its message, and formats we parse ourselves skip the child") {
  CHECK(readerMayCrash("a.IV"));
  CHECK(readerMayCrash("b.step"));
  CHECK_FALSE(readerMayCrash("c.obj"));
  CHECK_FALSE(readerMayCrash("d.glb"));
  CHECK_THROWS_WITH_AS(readInChildProcess(kData + "/fuzz_regressions/inventor_strip_index_past_coordinates.iv", {}),
                       doctest::Contains("coordIndex[11] = 29999 is past its 8 coordinates"), InputError);
  CHECK(readInChildProcess(kData + "/iv_simpleEngine/simpleEngine.iv", {}).parts.size() == 10);
}

TEST_CASE("cancel while the child reads kills it and throws Cancelled") {
  RecordingTaskContext ctx;
  ctx.cancel();  // before the child can finish even the smallest file
  LoadOptions options;
  options.task = &ctx;
  CHECK_THROWS_AS(readInChildProcess(kData + "/step_as1-oc-214/as1-oc-214.stp", options), Cancelled);
}

// The workbench reads in a child while its UI, GL driver and task threads allocate and format.
// A bare fork copied whichever allocator lock one of them held at that instant (AddressSanitizer's
// allocator has no fork handler in GCC 12), and the copy hung on its first allocation: CI's
// sanitizer pass timed out in the workbench's STEP test. A spawned process starts clean.
TEST_CASE("reading in the child while other threads allocate never hangs") {
  std::atomic<bool> stop{false};
  std::vector<std::thread> busy;
  for (int t = 0; t < 3; ++t)
    busy.emplace_back([&stop, t] {
      std::vector<std::string> held(64);
      for (std::size_t i = 0; !stop.load(std::memory_order_relaxed); ++i)
        held[i % held.size()] = std::to_string(i * (t + 1)) + std::string(16 + i % 4096, 'x');
    });
  for (int i = 0; i < dismantle::test::effort(20, 6); ++i) CHECK(readInChildProcess(kData + "/iv_simpleEngine/simpleEngine.iv", {}).parts.size() == 10);
  stop = true;
  for (std::thread& t : busy) t.join();
}

TEST_CASE("the reader program is found beside the executable or in the build tree, and refuses bad arguments") {
  const std::string program = readerProgram();
  REQUIRE_FALSE(program.empty());
  CHECK(std::filesystem::path(program).filename() == "dismantle-read");
  // By hand, without the arguments dismantle passes: a usage line and status 2, no read.
  const std::string command = "'" + program + "' extra 2>/dev/null";
  const int status = std::system(command.c_str());
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
}
