#pragma once
// How removal actions read in the workbench: axis directions by name ("S(+z)", "D(+z, -y)"),
// any other direction as three numbers, so the editor, the plan list and the log agree.
#include <string>

#include "engine/plan/action_syntax.h"  // keyDirection, directionText, actionKeyText (shared with the CLI)

namespace dismantle::ui {

// A chosen (or designated) action with its sample / stop, e.g. "D(+z, +y) @ stop 24".
std::string chosenActionText(const ChosenAction& a);

}  // namespace dismantle::ui
