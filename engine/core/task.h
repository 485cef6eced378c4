#pragma once
// The one shape of background work (ARCHITECTURE.md practice 4): a task receives a TaskContext,
// reports progress(fraction, stage), polls cancelled() and logs warnings. Stages document how
// often they poll; a cancelled stage throws dismantle::Cancelled and leaves its inputs untouched.
#include <atomic>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace dismantle {

class TaskContext {
 public:
  virtual ~TaskContext() = default;
  // fraction in [0,1] of the current stage; stage is a short human name ("shrinking").
  virtual void progress(double fraction, std::string_view stage) = 0;
  virtual bool cancelled() const = 0;
  virtual void warn(std::string message) = 0;

  // Convenience for loops: throws Cancelled when the task was cancelled.
  void throwIfCancelled() const;
};

// Thread-safe context that records everything; used by the CLI, the UI queue and tests.
class RecordingTaskContext : public TaskContext {
 public:
  void progress(double fraction, std::string_view stage) override;
  bool cancelled() const override { return cancel_.load(std::memory_order_relaxed); }
  void warn(std::string message) override;

  void cancel() { cancel_.store(true, std::memory_order_relaxed); }
  double fraction() const { return fraction_.load(std::memory_order_relaxed); }
  std::string stage() const;
  std::vector<std::string> warnings() const;

 private:
  std::atomic<bool> cancel_{false};
  std::atomic<double> fraction_{0.0};
  mutable std::mutex mutex_;
  std::string stage_;
  std::vector<std::string> warnings_;
};

// A context that ignores progress and is never cancelled (one-off use, tests).
class NullTaskContext : public TaskContext {
 public:
  void progress(double, std::string_view) override {}
  bool cancelled() const override { return false; }
  void warn(std::string) override {}
};

}  // namespace dismantle
