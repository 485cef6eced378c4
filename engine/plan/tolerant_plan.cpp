#include "engine/plan/tolerant_plan.h"

#include <algorithm>

#include "engine/core/error.h"

namespace dismantle {
namespace {

std::optional<int> singularIndex(const PartActions& a, const ActionKey& key) {
  for (std::size_t i = 0; i < a.singular.size(); ++i)
    if (singularKey(a.singular[i].dir) == key) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> dualIndex(const PartActions& a, const ActionKey& key) {
  for (std::size_t i = 0; i < a.dual.size(); ++i)
    if (dualKey(a.dual[i].primary, a.dual[i].secondary) == key) return static_cast<int>(i);
  return std::nullopt;
}

void blockSample(SingularAction& s, int blocker, int sample) {
  auto it = std::lower_bound(s.blockers.begin(), s.blockers.end(), blocker,
                             [](const SingularBlocker& b, int part) { return b.part < part; });
  if (it == s.blockers.end() || it->part != blocker) it = s.blockers.insert(it, SingularBlocker{blocker, 0});
  it->mask |= SampleMask{1} << sample;
}

void blockPrimaryFrom(DualAction& d, int blocker, int stop) {
  auto it = std::lower_bound(d.primaryBlockers.begin(), d.primaryBlockers.end(), blocker,
                             [](const PrimaryBlocker& b, int part) { return b.part < part; });
  if (it == d.primaryBlockers.end() || it->part != blocker)
    it = d.primaryBlockers.insert(it, PrimaryBlocker{blocker, std::max(1, stop)});
  it->firstBlockedStop = std::min(it->firstBlockedStop, std::max(1, stop));
}

void blockSecondaryStop(DualAction& d, int blocker, int stop) {
  auto it = std::lower_bound(d.secondaryBlockers.begin(), d.secondaryBlockers.end(), blocker,
                             [](const SecondaryBlocker& b, int part) { return b.part < part; });
  if (it == d.secondaryBlockers.end() || it->part != blocker) it = d.secondaryBlockers.insert(it, SecondaryBlocker{blocker, {}});
  std::vector<StopRange>& r = it->stops;
  r.push_back({stop, stop});
  std::sort(r.begin(), r.end(), [](const StopRange& a, const StopRange& b) { return a.first < b.first; });
  std::vector<StopRange> merged;  // sorted, disjoint (and adjacent ranges joined)
  for (const StopRange& x : r)
    if (!merged.empty() && x.first <= merged.back().last + 1) merged.back().last = std::max(merged.back().last, x.last);
    else merged.push_back(x);
  r = std::move(merged);
}

}  // namespace

StaticInfo& CheckedInfo::writable() {
  if (!copy_) copy_ = std::make_unique<StaticInfo>(*original_);
  return *copy_;
}

std::vector<AddedRelation> relationsForSteps(const StaticInfo& info, const Assembly& as, const PlanResult& plan,
                                             const PartitionTree& tree, const std::vector<StepInterference>& steps,
                                             const InterferenceMeter& meter) {
  std::vector<AddedRelation> added;
  const auto presentPerStep = partsPresentPerStep(plan, tree, static_cast<int>(as.parts.size()));
  for (std::size_t i = 0; i < plan.sequence.size(); ++i) {
    const SequenceStep& step = plan.sequence[i];
    const ChosenAction& a = step.action;
    if (!(steps[i].depth > meter.tolerance()) || a.type == ActionType::Extended) continue;
    const std::vector<char>& present = presentPerStep[i];
    // Every moving part over τ against every present part, so one round settles the step.
    for (int m : tree.node(step.partition).parts) {
      const PartActions& acts = info.actions[m];
      const bool known = a.type == ActionType::Singular ? singularIndex(acts, a.key) && a.sample >= 0
                                                        : dualIndex(acts, a.key).has_value();
      if (!known) continue;
      for (int b = 0; b < static_cast<int>(as.parts.size()); ++b) {
        if (!present[b]) continue;
        const double d = meter.pairDepth(m, b, a.path(info.delta), true, meter.tolerance());
        if (!(d > meter.tolerance())) continue;
        AddedRelation r{m, a.key, b, -1, -1, false, d};
        if (a.type == ActionType::Singular) {
          r.sample = a.sample;
        } else {
          r.stop = a.stop;
          // The primary leg alone (finite) already too deep: every stop from here on is.
          const Vec3 primaryLeg = a.primary * (a.stop * info.delta);
          r.primary = a.stop > 0 && meter.pairDepth(m, b, {primaryLeg}, false, meter.tolerance()) > meter.tolerance();
        }
        added.push_back(r);
      }
    }
  }
  return added;
}

void addRelations(StaticInfo& info, const std::vector<AddedRelation>& relations) {
  for (const AddedRelation& r : relations) {
    PartActions& acts = info.actions[r.part];
    if (r.key.type == ActionType::Singular) {
      blockSample(acts.singular[*singularIndex(acts, r.key)], r.blocker, r.sample);
    } else {
      DualAction& d = acts.dual[*dualIndex(acts, r.key)];
      if (r.primary) blockPrimaryFrom(d, r.blocker, r.stop);
      else blockSecondaryStop(d, r.blocker, r.stop);
    }
  }
}

TolerantPlan planWithinTolerance(Planner& planner, CheckedInfo& info, const InterferenceMeter& meter, int maxRounds) {
  if (&planner.info() != &info.current()) throw Error("internal error: the planner plans on other information");
  TolerantPlan out;
  for (out.rounds = 1;; ++out.rounds) {
    const PlanResult& plan = planner.plan();
    // "Over τ?" is all a round needs; the plan that comes out is measured in full.
    const auto over = meter.measurePlan(plan, planner.tree(), meter.tolerance());
    std::vector<AddedRelation> more;
    if (out.rounds < maxRounds) more = relationsForSteps(info.current(), planner.assembly(), plan, planner.tree(), over, meter);
    if (more.empty()) {
      out.interference = meter.measurePlan(plan, planner.tree());
      break;
    }
    addRelations(info.writable(), more);
    planner.rebase(info.current());
    out.added.insert(out.added.end(), more.begin(), more.end());
  }
  for (std::size_t i = 0; i < out.interference.size(); ++i)
    if (out.interference[i].depth > meter.tolerance()) out.overTolerance.push_back(static_cast<int>(i));
  return out;
}

}  // namespace dismantle
