#include "engine/core/task.h"

#include "engine/core/error.h"

namespace dismantle {

void TaskContext::throwIfCancelled() const {
  if (cancelled()) throw Cancelled();
}

void RecordingTaskContext::progress(double fraction, std::string_view stage) {
  fraction_.store(fraction, std::memory_order_relaxed);
  std::lock_guard lock(mutex_);
  if (stage_ != stage) stage_ = std::string(stage);
}

void RecordingTaskContext::warn(std::string message) {
  std::lock_guard lock(mutex_);
  warnings_.push_back(std::move(message));
}

std::string RecordingTaskContext::stage() const {
  std::lock_guard lock(mutex_);
  return stage_;
}

std::vector<std::string> RecordingTaskContext::warnings() const {
  std::lock_guard lock(mutex_);
  return warnings_;
}

}  // namespace dismantle
