// Cancel at random moments (issue 15): preprocessing (CPU backend) is started and cancelled again
// and again at a random point of its run. Each run either throws Cancelled or completes with the
// same static information as an uncancelled run; the results made before stay valid and plan;
// nothing crashes, and under the sanitizer build nothing leaks (the ctest
// `cancel_storm_no_leaks` runs this case with LeakSanitizer on). DISMANTLE_CANCEL_RUNS=1000 is the
// long form (tests/bench/RESULTS.md).
#include <doctest/doctest.h>

#include <chrono>
#include <cstdlib>
#include <random>
#include <thread>

#include "engine/core/error.h"
#include "engine/core/task.h"
#include "engine/io/load.h"
#include "engine/plan/planner.h"
#include "engine/preprocess/pipeline.h"
#include "engine/store/static_info_file.h"
#include "test_effort.h"

using namespace dismantle;

namespace {

int cancelRuns() {
  if (const char* v = std::getenv("DISMANTLE_CANCEL_RUNS"); v && *v) return std::atoi(v);
  return test::effort(40, 12);
}

StaticInfo preprocessed(const Assembly& as, TaskContext& ctx) {
  PreprocessParams params;
  params.backend = "cpu";
  return preprocess(as, params, ctx, "cancel-storm");
}

}  // namespace

TEST_CASE("preprocessing cancelled at random moments throws Cancelled or finishes, and the previous results stay usable") {
  const Assembly as = loadAssembly(std::string(DISMANTLE_SOURCE_DIR) + "/samples/crate.obj");
  NullTaskContext quiet;
  const auto t0 = std::chrono::steady_clock::now();
  const StaticInfo previous = preprocessed(as, quiet);
  const auto full = std::chrono::steady_clock::now() - t0;
  const std::string previousBytes = encodeStaticInfo(previous);

  std::mt19937 rng(15);
  // Up to 1.2 runs' time, so some cancels come after the end and the run completes.
  std::uniform_int_distribution<long> delayUs(0, std::chrono::duration_cast<std::chrono::microseconds>(full * 6 / 5).count());
  const int runs = cancelRuns();
  int cancelled = 0, completed = 0;
  for (int r = 0; r < runs; ++r) {
    RecordingTaskContext ctx;
    const long delay = delayUs(rng);
    std::thread canceller([&] {
      std::this_thread::sleep_for(std::chrono::microseconds(delay));
      ctx.cancel();
    });
    try {
      const StaticInfo info = preprocessed(as, ctx);
      ++completed;
      CHECK(encodeStaticInfo(info) == previousBytes);  // a run that was not stopped in time is whole
    } catch (const Cancelled&) {
      ++cancelled;
    }
    canceller.join();
  }
  MESSAGE(runs << " runs cancelled after 0 to " << std::chrono::duration_cast<std::chrono::milliseconds>(full * 6 / 5).count()
                << " ms: " << cancelled << " cancelled, " << completed << " completed");
  CHECK(cancelled > 0);
  // The results from before are untouched and still plan, and a run now is the same as before.
  CHECK(encodeStaticInfo(previous) == previousBytes);
  CHECK(validateStaticInfo(previous).empty());
  Planner planner(as, previous);
  planner.setRequired(planner.tree().leafOf(0), true);
  CHECK(planner.plan().peeledCount() > 0);
  CHECK(encodeStaticInfo(preprocessed(as, quiet)) == previousBytes);
}
