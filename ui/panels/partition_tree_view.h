#pragma once
// The planner's partition tree, drawn inside the Partitions panel (see partition_tree_view.cpp).
#include "engine/session/plan_session.h"

namespace dismantle::ui {

class Workbench;
void drawPartitionTree(Workbench& wb, PlanSession& session);

}  // namespace dismantle::ui
