#pragma once
// Groups of script commands that live in files of their own (script.cpp keeps the parser, the
// runner and the view commands). Each returns false when `c` is not one of its commands.
#include "ui/workbench/script.h"

namespace dismantle::ui {

class Workbench;

bool runPlanCommand(Workbench& wb, const ScriptCommand& c);       // script_plan.cpp
bool runAnimationCommand(Workbench& wb, const ScriptCommand& c);  // script_animation.cpp

}  // namespace dismantle::ui
