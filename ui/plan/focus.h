#pragma once
// The focus partition (thesis §4.2.2): the partition whose immediate children the planning view
// shows as the working set; the user enters a child or steps to the parent. These are the tree
// questions the workbench asks about it; the focus itself lives in the Workbench.
#include <vector>

#include "engine/plan/partition_tree.h"

namespace dismantle::ui {

// A partition can be focused when it is alive and has children (a part has none).
bool focusable(const PartitionTree& t, int partition);
// P0, ..., focus: the breadcrumb.
std::vector<int> focusPath(const PartitionTree& t, int focus);
// Whether `partition` is the focus or lies below it.
bool insideFocus(const PartitionTree& t, int focus, int partition);
// The child of the focus holding `part` (what a click on the part selects), −1 outside the focus.
int childInFocus(const PartitionTree& t, int focus, int part);
// Per part: inside the focus partition.
std::vector<char> partsInFocus(const PartitionTree& t, int focus);
// Per part: the index, among the focus's children, of the child holding it; −1 outside the focus.
std::vector<int> childIndexInFocus(const PartitionTree& t, int focus);
// After an edit (collapse, undo of a fuse) the focus may be gone: the deepest partition of the
// old path that is still focusable and still on a chain of parents from P0.
int recoverFocus(const PartitionTree& t, const std::vector<int>& oldPath);

}  // namespace dismantle::ui
