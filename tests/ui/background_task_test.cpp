// Background tasks: results arrive on the main thread, cancel reports Cancelled, destruction
// joins (no hang, no late delivery to a replaced task).
#include <doctest/doctest.h>

#include <chrono>
#include <thread>

#include "engine/core/error.h"
#include "ui/workbench/background_task.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {
void drainUntil(MainThreadQueue& q, const bool& flag) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!flag && std::chrono::steady_clock::now() < end) {
    q.drain();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}
}  // namespace

TEST_CASE("a finished task delivers its outcome through the queue, not from the worker") {
  MainThreadQueue queue;
  bool done = false;
  int value = 0;
  const auto mainThread = std::this_thread::get_id();
  std::thread::id finishedOn;
  BackgroundTask task(
      "sum", queue,
      [&](TaskContext& ctx) {
        for (int i = 1; i <= 100; ++i) {
          ctx.progress(i / 100.0, "adding");
          value += i;
        }
      },
      [&](BackgroundTask::Outcome o, const std::string&) {
        CHECK(o == BackgroundTask::Outcome::Done);
        finishedOn = std::this_thread::get_id();
        done = true;
      });
  drainUntil(queue, done);
  REQUIRE(done);
  CHECK(value == 5050);
  CHECK(finishedOn == mainThread);
  CHECK_FALSE(task.running());
  REQUIRE(task.progress().stages().size() == 1);
  CHECK(task.progress().stages()[0].fraction == doctest::Approx(1.0));
}

TEST_CASE("cancel makes a polling task end as Cancelled, failures carry their message") {
  MainThreadQueue queue;
  bool done = false;
  BackgroundTask::Outcome outcome = BackgroundTask::Outcome::Done;
  BackgroundTask task(
      "forever", queue,
      [](TaskContext& ctx) {
        for (;;) {
          ctx.throwIfCancelled();
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
      },
      [&](BackgroundTask::Outcome o, const std::string&) { outcome = o, done = true; });
  task.cancel();
  drainUntil(queue, done);
  CHECK(done);
  CHECK(outcome == BackgroundTask::Outcome::Cancelled);

  bool failed = false;
  std::string message;
  BackgroundTask bad(
      "bad", queue, [](TaskContext&) { throw InputError("x.obj", "truncated"); },
      [&](BackgroundTask::Outcome o, const std::string& m) {
        failed = o == BackgroundTask::Outcome::Failed;
        message = m;
      });
  bool any = false;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!failed && std::chrono::steady_clock::now() < end) queue.drain(), any = true;
  CHECK(any);
  CHECK(failed);
  CHECK(message == "x.obj: truncated");
}

TEST_CASE("destroying a running task joins it and drops its late result") {
  MainThreadQueue queue;
  bool delivered = false;
  const auto t0 = std::chrono::steady_clock::now();
  {
    BackgroundTask task(
        "slow", queue,
        [](TaskContext& ctx) {
          while (!ctx.cancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
        },
        [&](BackgroundTask::Outcome, const std::string&) { delivered = true; });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }  // destructor: cancel + join
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
  queue.drain();
  CHECK_FALSE(delivered);
}
