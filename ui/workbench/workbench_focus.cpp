// The focus partition (thesis §4.2.2): "at each point in time, the system registers a designated
// focus partition, whose immediate children are being displayed". The user enters a selected
// partition or steps to the parent; clicks then select the focus's children, the rest of the
// assembly is context (appearance.cpp), the view frames the focus, and the Plan panel shows the
// steps inside it. Planning itself is unchanged: the planner peels from P0 and observes the
// children of removed partitions (Alg. 4.1), so the plan inside the focus is part of the plan.
#include "ui/plan/focus.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {

std::vector<int> Workbench::focusPath() const {
  if (!doc_.plan) return {PartitionTree::kRoot};
  return dismantle::ui::focusPath(doc_.plan->planner().tree(), focus_);
}

int Workbench::partitionInFocus(int part) const {
  return doc_.plan ? childInFocus(doc_.plan->planner().tree(), focus_, part) : -1;
}

bool Workbench::setFocus(int x) {
  if (!doc_.plan) {
    log(LogEntry::Level::Warning, "focus: the partition tree needs static information; preprocess first");
    return false;
  }
  const PartitionTree& t = doc_.plan->planner().tree();
  if (!focusable(t, x)) {
    log(LogEntry::Level::Warning,
        "focus: " +
            (t.valid(x) ? doc_.plan->label(x) + " is a part; it has no children to show" : "no such partition"));
    return false;
  }
  focus_ = x;
  focusTrail_ = dismantle::ui::focusPath(t, x);
  // The selection was made among the previous working set's partitions.
  selection_.clear();
  selectedPartitions_.clear();
  sceneDirty_ = true;
  fitView(false);
  log(LogEntry::Level::Info, "focus: " + (x == PartitionTree::kRoot ? std::string("P0") : doc_.plan->label(x)));
  return true;
}

void Workbench::focusSelected() {
  const int x = editedPartition();
  if (x < 0) {
    log(LogEntry::Level::Warning, "focus: select one partition to enter it");
    return;
  }
  setFocus(x);
}

void Workbench::focusParent() {
  if (!doc_.plan || focus_ == PartitionTree::kRoot) return;
  const int previous = focus_;
  // Selecting the partition just left shows where the user came from; Enter goes back in.
  if (setFocus(doc_.plan->planner().tree().node(previous).parent)) selectPartition(previous, false);
}

void Workbench::keepFocusValid() {
  if (!doc_.plan) {
    focus_ = PartitionTree::kRoot;
    focusTrail_ = {PartitionTree::kRoot};
    return;
  }
  const PartitionTree& t = doc_.plan->planner().tree();
  if (!focusable(t, focus_)) {
    focus_ = recoverFocus(t, focusTrail_);
    sceneDirty_ = true;
  }
  focusTrail_ = dismantle::ui::focusPath(t, focus_);
}

}  // namespace dismantle::ui
