#pragma once
// Background work for the workbench (ARCHITECTURE.md practice 4). A task runs on its own worker
// thread with a StageProgress context; its result (or failure) comes back as a closure posted to
// the MainThreadQueue, which the UI drains once per frame. Workers never touch GL or ImGui. The
// destructor cancels and joins, so closing the window during a task never crashes or hangs
// longer than the task's cancellation latency.
#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "engine/core/task.h"

namespace dismantle::ui {

class MainThreadQueue {
 public:
  void post(std::function<void()> f);
  // Runs everything posted so far, on the calling (main) thread.
  void drain();

 private:
  std::mutex mutex_;
  std::vector<std::function<void()>> pending_;
};

// Progress of every stage seen so far, in order (one bar per stage in the UI).
class StageProgress final : public TaskContext {
 public:
  struct Stage {
    std::string name;
    double fraction = 0;
  };
  void progress(double fraction, std::string_view stage) override;
  bool cancelled() const override { return cancel_.load(); }
  void warn(std::string message) override;

  void cancel() { cancel_.store(true); }
  std::vector<Stage> stages() const;
  std::vector<std::string> warnings() const;

 private:
  std::atomic<bool> cancel_{false};
  mutable std::mutex mutex_;
  std::vector<Stage> stages_;
  std::vector<std::string> warnings_;
};

class BackgroundTask {
 public:
  enum class Outcome { Done, Cancelled, Failed };
  // `work` runs on the worker; `finish(outcome, error message)` runs on the main thread after
  // `work` returns or throws (dismantle::Cancelled → Cancelled).
  BackgroundTask(std::string name, MainThreadQueue& queue, std::function<void(TaskContext&)> work,
                 std::function<void(Outcome, const std::string&)> finish);
  ~BackgroundTask();
  BackgroundTask(const BackgroundTask&) = delete;
  BackgroundTask& operator=(const BackgroundTask&) = delete;

  const std::string& name() const { return name_; }
  void cancel() { progress_->cancel(); }
  bool cancelRequested() const { return progress_->cancelled(); }
  bool running() const { return running_->load(); }
  const StageProgress& progress() const { return *progress_; }

 private:
  std::string name_;
  std::shared_ptr<StageProgress> progress_;
  std::shared_ptr<std::atomic<bool>> running_;
  // False once this task object is gone: a result it posted is then dropped, never delivered
  // to whoever replaced it.
  std::shared_ptr<std::atomic<bool>> alive_;
  std::thread worker_;
};

}  // namespace dismantle::ui
