#pragma once
// Groups of script commands that live in files of their own (script.cpp keeps the parser, the
// runner and the view commands). Each returns false when `c` is not one of its commands.
#include <map>
#include <string>
#include <vector>

#include "ui/workbench/script.h"

namespace dismantle::ui {

class Workbench;

struct ScriptSpec {
  int minArgs, maxArgs;  // maxArgs < 0: any number
  const char* help;      // its line of `dismantle --help-script`
};
// Every command by name (script_specs.cpp).
const std::map<std::string, ScriptSpec>& scriptSpecs();

// The parts named (each must exist), or the selection when no name is given.
std::vector<int> scriptParts(const Workbench& wb, const std::vector<std::string>& names);

bool runPlanCommand(Workbench& wb, const ScriptCommand& c);       // script_plan.cpp
bool runAnimationCommand(Workbench& wb, const ScriptCommand& c);  // script_animation.cpp
bool runVisibilityCommand(Workbench& wb, const ScriptCommand& c); // script_visibility.cpp
bool runDocumentCommand(Workbench& wb, const ScriptCommand& c);   // script_document.cpp

}  // namespace dismantle::ui
