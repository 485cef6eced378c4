#include "engine/session/plan_session.h"

#include <algorithm>
#include <cmath>

#include "engine/plan/peeling.h"

namespace dismantle {

PlanSession::PlanSession(std::shared_ptr<const Assembly> assembly, std::shared_ptr<const StaticInfo> info)
    : assembly_(std::move(assembly)),
      info_(std::move(info)),
      checked_(*info_),
      planner_(std::make_unique<Planner>(*assembly_, checked_.current())) {}

const InterferenceMeter& PlanSession::meter() {
  if (!meter_) meter_ = std::make_unique<InterferenceMeter>(*assembly_, *info_);
  return *meter_;
}

const PlanResult& PlanSession::plan() {
  const PlanResult& current = planner_->plan();
  if (checkedPlan_ != 0 && checkedPlan_ == planner_->lastPlanStats().plans) return current;
  // 'off' measures and reports only: one round.
  tolerant_ = planWithinTolerance(*planner_, checked_, meter(), std::isfinite(meter().tolerance()) ? 32 : 1);
  toleranceRelations_ += tolerant_.added.size();
  const PlanResult& checked = planner_->plan();
  checkedPlan_ = planner_->lastPlanStats().plans;
  return checked;
}

const std::vector<StepInterference>& PlanSession::interference() {
  plan();
  return tolerant_.interference;
}

std::size_t PlanSession::stepsOverTolerance() {
  plan();
  return tolerant_.overTolerance.size();
}

StepInterference PlanSession::deepestInterference(const std::vector<int>& partitions) {
  const PlanResult& p = plan();
  StepInterference worst;
  for (std::size_t i = 0; i < p.sequence.size() && i < tolerant_.interference.size(); ++i)
    if (std::find(partitions.begin(), partitions.end(), p.sequence[i].partition) != partitions.end() &&
        tolerant_.interference[i].depth > worst.depth)
      worst = tolerant_.interference[i];
  return worst;
}

int PlanSession::topPartitionOf(int part) const {
  const PartitionTree& t = planner_->tree();
  return t.childOfAncestorContaining(PartitionTree::kRoot, t.leafOf(part));
}

std::string PlanSession::partNames(int partition, std::size_t max) const {
  const auto& parts = planner_->tree().node(partition).parts;
  std::string s;
  for (std::size_t i = 0; i < parts.size() && i < max; ++i)
    s += (i ? ", " : "") + assembly_->parts[std::size_t(parts[i])].name;
  if (parts.size() > max) s += " +" + std::to_string(parts.size() - max);
  return s;
}

std::string PlanSession::label(int partition) const {
  const PartitionTree& t = planner_->tree();
  if (partition == PartitionTree::kRoot) return "P0";
  if (t.isLeaf(partition)) return assembly_->parts[std::size_t(partition - 1)].name;
  if (!t.node(partition).name.empty()) return t.node(partition).name;  // the file's subassembly
  return "P" + std::to_string(partition) + "  " + partNames(partition);
}

std::vector<char> PlanSession::requiredParts() const {
  const PartitionTree& t = planner_->tree();
  std::vector<char> out(assembly_->parts.size(), 0);
  for (const PartitionNode& n : t.nodes())
    if (n.alive && n.required)
      for (int q : n.parts) out[std::size_t(q)] = 1;
  return out;
}

bool PlanSession::partRequired(int part) const {
  const PartitionTree& t = planner_->tree();
  for (int x = t.leafOf(part); x >= 0; x = t.node(x).parent)
    if (t.node(x).required) return true;
  return false;
}

std::vector<char> PlanSession::involvedParts() {
  std::vector<char> out = requiredParts();
  for (const SequenceStep& s : plan().sequence)
    for (int q : planner_->tree().node(s.partition).parts) out[std::size_t(q)] = 1;
  return out;
}

std::vector<char> PlanSession::problemParts() {
  std::vector<char> out(assembly_->parts.size(), 0);
  for (const Problem& p : plan().problems)
    if (planner_->tree().valid(p.partition))
      for (int q : planner_->tree().node(p.partition).parts) out[std::size_t(q)] = 1;
  return out;
}

std::vector<char> PlanSession::suggestionParts(std::size_t i) {
  const std::vector<FusionSuggestion>& all = plan().suggestions;
  if (i >= all.size()) return {};
  std::vector<char> out(assembly_->parts.size(), 0);
  for (int q : planner_->tree().partsOf(all[i].fused())) out[std::size_t(q)] = 1;  // the plan's own partitions: valid
  return out;
}

const SequenceStep* PlanSession::stepOf(int partition) {
  for (const SequenceStep& s : plan().sequence)
    if (s.partition == partition) return &s;
  return nullptr;
}

std::vector<PlanSession::ActionState> PlanSession::actionStates(int partition) const {
  std::vector<ActionState> out;
  const PartitionTree& t = planner_->tree();
  if (!t.valid(partition) || partition == PartitionTree::kRoot) return out;
  const auto designated = t.node(partition).designated;
  // Each action is evaluated as if it were designated: PeelingRun::evaluate then answers for
  // that action alone, with the engine's own freedom rules (sample masks, dual chains).
  for (const ActionKey& key : planner_->actionsOf(partition)) {
    ActionState s;
    s.key = key;
    s.designated = designated && designated->key == key;
    ProblemState state = planner_->state();
    PartitionNode& nd = state.tree.node(partition);
    nd.extendedLegs.reset();
    nd.designated = s.designated ? *designated : Designation{key, std::nullopt, std::nullopt};
    PeelingRun run(planner_->index(), state);
    s.free = run.evaluate(partition);
    const auto blockers = run.activeBlockers(partition);
    if (!blockers.empty()) s.blockers = blockers.front().blockers;
    if (key.type == ActionType::Dual) s.stops = run.dualStopStates(partition, key);
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<StopState> PlanSession::dualStops(int partition, const ActionKey& key) const {
  const PartitionTree& t = planner_->tree();
  if (!t.valid(partition) || partition == PartitionTree::kRoot || key.type != ActionType::Dual) return {};
  return PeelingRun(planner_->index(), planner_->state()).dualStopStates(partition, key);
}

std::vector<StopState> PlanSession::dualStopsWhenRemoved(int partition, const ActionKey& key) {
  const PlanResult& r = plan();
  std::size_t phase = r.peeling.size();
  for (std::size_t t = 0; t < r.peeling.size() && phase == r.peeling.size(); ++t)
    for (const Actor& a : r.peeling[t].actors)
      if (a.partition == partition) phase = t;
  if (phase == r.peeling.size() || key.type != ActionType::Dual) return {};
  const PartitionTree& t = planner_->tree();
  std::vector<char> gone(assembly_->parts.size(), 0);
  for (std::size_t u = 0; u < phase; ++u)
    for (const Actor& a : r.peeling[u].actors)
      for (int q : t.node(a.partition).parts) gone[std::size_t(q)] = 1;
  // A part removed before is as good as gone: erasing this action's relations to it is exactly
  // what PeelingRun would see at that phase (only siblings block, and removed ones do not).
  ProblemState state = planner_->state();
  for (int p : t.node(partition).parts) {
    const auto d = planner_->index().find(p, key);
    if (!d) return {};
    const DualAction& da = info_->actions[std::size_t(p)].dual[std::size_t(*d)];
    for (const PrimaryBlocker& b : da.primaryBlockers)
      if (gone[std::size_t(b.part)]) state.erased.push_back({p, key, b.part});
    for (const SecondaryBlocker& b : da.secondaryBlockers)
      if (gone[std::size_t(b.part)]) state.erased.push_back({p, key, b.part});
  }
  std::sort(state.erased.begin(), state.erased.end());
  state.erased.erase(std::unique(state.erased.begin(), state.erased.end()), state.erased.end());
  return PeelingRun(planner_->index(), state).dualStopStates(partition, key);
}

}  // namespace dismantle
