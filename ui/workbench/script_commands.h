#pragma once
// Groups of script commands that live in files of their own (script.cpp keeps the parser, the
// runner and the view commands). Each returns false when `c` is not one of its commands.
#include "ui/workbench/script.h"

namespace dismantle::ui {

class Workbench;

// The parts named (each must exist), or the selection when no name is given.
std::vector<int> scriptParts(const Workbench& wb, const std::vector<std::string>& names);

bool runPlanCommand(Workbench& wb, const ScriptCommand& c);       // script_plan.cpp
bool runAnimationCommand(Workbench& wb, const ScriptCommand& c);  // script_animation.cpp
bool runVisibilityCommand(Workbench& wb, const ScriptCommand& c); // script_visibility.cpp

}  // namespace dismantle::ui
