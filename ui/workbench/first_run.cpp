#include "ui/workbench/first_run.h"

#include "ui/workbench/workbench.h"

namespace dismantle::ui {

StarterProblem pressStarter() {
  StarterProblem s;
  s.fixed = {"base"};
  s.required = {"platen"};
  s.explosion = true;
  s.hint = "Press A to watch the platen come out phase by phase, or click a part and press R to require it too";
  return s;
}

void Workbench::applyStarter() {
  const StarterProblem starter = std::move(*starter_);
  starter_.reset();
  Planner& planner = doc_.plan->planner();
  for (const std::string& name : starter.required) {
    const auto p = doc_.assembly->findPart(name);
    if (!p) {
      log(LogEntry::Level::Warning, "the starter problem names no part '" + name + "' of " + doc_.path);
      continue;
    }
    planner.setRequired(planner.tree().leafOf(*p), true);
  }
  // Fixed for preprocessing already; information made without them (servesPlanning) fixes them here.
  for (const std::string& name : starter.fixed)
    if (const auto p = doc_.assembly->findPart(name); p && !doc_.info->fixed[std::size_t(*p)])
      planner.setPlannerFixed(*p, true);
  if (starter.explosion) setExplosion(true);
  hint_ = starter.hint;
  hintEdits_ = ~0ull;  // startPlanner sets it once this state counts as planned
  // The state at open: nothing to undo, nothing unsaved.
  history_.clear();
  doc_.modified = false;
}

}  // namespace dismantle::ui
