#pragma once
// What `dismantle` with no arguments shows (issue 14): not an empty problem but a plan — the
// bundled press with its base fixed and the platen required, planned, in the explosion preview
// (thesis §3.4.4.1), with a one-line hint in the status bar for the next thing to try.
#include <string>
#include <vector>

namespace dismantle::ui {

// A problem set up as the document opens, before the user's first edit: the state at open (not
// an edit to undo, not an unsaved change).
struct StarterProblem {
  std::vector<std::string> fixed;     // part names, fixed for preprocessing (cached as `render --fixed`)
  std::vector<std::string> required;  // part names
  bool explosion = true;
  std::string hint;  // shown in the status bar until the first edit
};

// The press (samples/press.obj): base fixed, platen required.
StarterProblem pressStarter();

}  // namespace dismantle::ui
