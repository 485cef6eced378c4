#include "ui/workbench/background_task.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "engine/core/error.h"

namespace dismantle::ui {

void MainThreadQueue::post(std::function<void()> f) {
  std::lock_guard lock(mutex_);
  pending_.push_back(std::move(f));
}

void MainThreadQueue::drain() {
  std::vector<std::function<void()>> now;
  {
    std::lock_guard lock(mutex_);
    now.swap(pending_);
  }
  for (auto& f : now) f();
}

void StageProgress::progress(double fraction, std::string_view stage) {
  std::lock_guard lock(mutex_);
  if (stages_.empty() || stages_.back().name != stage) {
    // A stage that reappears (rare) keeps its own bar.
    for (auto& s : stages_)
      if (s.name == stage) {
        s.fraction = fraction;
        return;
      }
    if (!stages_.empty()) stages_.back().fraction = 1.0;  // the previous stage is over
    stages_.push_back({std::string(stage), fraction});
    return;
  }
  stages_.back().fraction = fraction;
}

void StageProgress::warn(std::string message) {
  std::lock_guard lock(mutex_);
  warnings_.push_back(std::move(message));
}

std::vector<StageProgress::Stage> StageProgress::stages() const {
  std::lock_guard lock(mutex_);
  return stages_;
}

std::vector<std::string> StageProgress::warnings() const {
  std::lock_guard lock(mutex_);
  return warnings_;
}

BackgroundTask::BackgroundTask(std::string name, MainThreadQueue& queue, std::function<void(TaskContext&)> work,
                               std::function<void(Outcome, const std::string&)> finish)
    : name_(std::move(name)),
      progress_(std::make_shared<StageProgress>()),
      running_(std::make_shared<std::atomic<bool>>(true)),
      alive_(std::make_shared<std::atomic<bool>>(true)) {
  worker_ = std::thread([&queue, work = std::move(work), finish = std::move(finish), progress = progress_,
                         running = running_, alive = alive_] {
    // Background work yields to the UI thread: on a machine with few cores the frames (and
    // llvmpipe's render threads) would otherwise wait behind it. Linux nice values are per
    // thread and inherited by threads it starts (the parallel stages' worker pool, when it
    // first starts here); failure to renice is harmless.
    setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
    Outcome outcome = Outcome::Done;
    std::string message;
    try {
      work(*progress);
      if (progress->cancelled()) outcome = Outcome::Cancelled;
    } catch (const Cancelled&) {
      outcome = Outcome::Cancelled;
      message = "cancelled";
    } catch (const std::exception& e) {
      outcome = Outcome::Failed;
      message = e.what();
    } catch (...) {
      outcome = Outcome::Failed;
      message = "unknown error";
    }
    // `running` flips on the main thread together with the result, so the UI never sees a
    // finished task without its result.
    queue.post([finish, outcome, message, running, alive] {
      running->store(false);
      if (alive->load()) finish(outcome, message);
    });
  });
}

BackgroundTask::~BackgroundTask() {
  alive_->store(false);
  progress_->cancel();
  if (worker_.joinable()) worker_.join();
}

}  // namespace dismantle::ui
