#pragma once
// Long computations run from the command line (preprocess, and render when a model has no
// static information yet): progress on stderr, one line per stage with its time and a live
// percentage on a terminal; Ctrl-C (SIGINT) cancels at the next poll of the running stage.
#include <chrono>
#include <csignal>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>

#include "engine/core/task.h"

namespace dismantle::app {

// SIGINT sets a flag the stages poll (CliTaskContext::cancelled); the handler is one-shot, so a
// second Ctrl-C kills at once. Restores the previous handler when it goes.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction previous_ {};
};

class CliTaskContext : public TaskContext {
 public:
  explicit CliTaskContext(bool quiet);
  void progress(double fraction, std::string_view stage) override;
  bool cancelled() const override;
  void warn(std::string message) override;
  void finish();  // ends the running stage's line

 private:
  void finishLine(std::chrono::steady_clock::time_point now);
  bool quiet_, tty_;
  std::mutex mutex_;
  std::string stage_;
  int percent_ = -1;
  std::chrono::steady_clock::time_point start_;
};

// All of a task's reports as one stage, with the inner context's cancel check: loading a model
// ("tessellating 12 of 40 shapes" ...) is one line on stderr, not one per text the reader gives.
class OneStage final : public TaskContext {
 public:
  OneStage(TaskContext& inner, std::string stage) : inner_(inner), stage_(std::move(stage)) {}
  void progress(double fraction, std::string_view) override { inner_.progress(fraction, stage_); }
  bool cancelled() const override { return inner_.cancelled(); }
  void warn(std::string message) override { inner_.warn(std::move(message)); }

 private:
  TaskContext& inner_;
  std::string stage_;
};

}  // namespace dismantle::app
