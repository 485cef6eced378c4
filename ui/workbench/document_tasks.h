#pragma once
// The open document's background work (ARCHITECTURE.md practice 4) as one small type: a slot per
// kind of task — loading a model, preprocessing it, sweeping an extended motion, exporting the
// instructions — and the queue their results come back through, drained on the main thread
// each frame. A task put in a slot replaces the previous one, whose destructor cancels and joins.
#include <memory>
#include <string>

#include "ui/workbench/background_task.h"

namespace dismantle::ui {

struct DocumentTasks {
  MainThreadQueue queue;  // declared before the tasks: they post into it until joined
  std::unique_ptr<BackgroundTask> load, preprocess, sweep;
  std::unique_ptr<BackgroundTask> exportPages;  // reads the planner's shapes: reset before the planner goes

  static bool running(const std::unique_ptr<BackgroundTask>& task) { return task && task->running(); }
  bool busy() const { return running(load) || running(preprocess) || running(sweep) || running(exportPages); }
  // The status bar's line: "Preprocessing  contacts 40%", else the load's ("" when neither).
  std::string line() const;
  // Cancels and joins the work that reads the document (sweep, preprocessing, load), in that order.
  void stopDocumentWork();
};

}  // namespace dismantle::ui
