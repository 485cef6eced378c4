#pragma once
// A TaskContext that keeps every report, in order: what a load told its task (the reader
// process's progress arrives through the parent, engine/io/reader_channel.h).
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/task.h"

namespace dismantle::test {

class TaskReports final : public TaskContext {
 public:
  void progress(double fraction, std::string_view stage) override;
  bool cancelled() const override { return false; }
  void warn(std::string message) override;
  bool hasStage(std::string_view stage) const;

  std::vector<std::pair<double, std::string>> stages;  // (fraction, stage) per report
  std::vector<std::string> warnings;

 private:
  mutable std::mutex mutex_;
};

}  // namespace dismantle::test
