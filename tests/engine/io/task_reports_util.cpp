#include "task_reports_util.h"

#include <algorithm>

namespace dismantle::test {

void TaskReports::progress(double fraction, std::string_view stage) {
  std::lock_guard lock(mutex_);
  stages.emplace_back(fraction, stage);
}

void TaskReports::warn(std::string message) {
  std::lock_guard lock(mutex_);
  warnings.push_back(std::move(message));
}

bool TaskReports::hasStage(std::string_view stage) const {
  std::lock_guard lock(mutex_);
  return std::any_of(stages.begin(), stages.end(), [&](const auto& s) { return s.second == stage; });
}

}  // namespace dismantle::test
