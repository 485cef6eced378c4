#pragma once
// How removal actions read in the workbench: axis directions by name ("S(+z)", "D(+z, -y)"),
// any other direction as three numbers, so the editor, the plan list and the log agree.
#include <string>

#include "engine/plan/plan_types.h"

namespace dismantle::ui {

// The direction stored in an action key (which = 0: singular d or dual primary, 1: dual secondary).
Vec3 keyDirection(const ActionKey& key, int which);
std::string directionText(const Vec3& d);
std::string actionKeyText(const ActionKey& key);
// A chosen (or designated) action with its sample / stop, e.g. "D(+z, +y) @ stop 24".
std::string chosenActionText(const ChosenAction& a);

}  // namespace dismantle::ui
