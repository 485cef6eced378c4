#include "ui/workbench/document_tasks.h"

#include <cstdio>

namespace dismantle::ui {

std::string DocumentTasks::line() const {
  const BackgroundTask* task = running(preprocess) ? preprocess.get() : load.get();
  if (!task) return "";
  std::string text = task->name();
  const auto stages = task->progress().stages();
  if (!stages.empty()) {
    char pct[32];
    std::snprintf(pct, sizeof pct, " %.0f%%", 100.0 * stages.back().fraction);
    text += "  " + stages.back().name + pct;
  }
  if (task->cancelRequested()) text += "  (cancelling)";
  return text;
}

void DocumentTasks::stopDocumentWork() {
  sweep.reset();
  preprocess.reset();
  load.reset();
}

}  // namespace dismantle::ui
