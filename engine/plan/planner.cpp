#include "engine/plan/planner.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "engine/core/error.h"
#include "engine/plan/constellations.h"
#include "engine/plan/diagnosis.h"
#include "engine/plan/hierarchy.h"
#include "engine/plan/imported_partitions.h"
#include "engine/plan/inseparable.h"
#include "engine/plan/peeling.h"
#include "engine/plan/suggestions.h"

namespace dismantle {

Planner::Planner(const Assembly& as, const StaticInfo& info) : as_(&as), info_(&info), index_(as, info) {
  const int n = static_cast<int>(as.parts.size());
  state_.tree = PartitionTree(n);
  importSubassemblies(state_.tree, as.subassemblies);
  sections_ = separatorSections(as, info.separator, info.contacts);
  std::vector<std::pair<int, int>> unities;
  for (const auto& [a, b] : info.unities)
    if (sections_.same(a, b)) unities.push_back({a, b});
  state_.tree.fuseUnities(unities);
  state_.plannerFixed.assign(n, false);
  for (const Part& p : as.parts) groupOfPart_.push_back(p.group);
}

const PartShapes& Planner::shapes() const {
  if (!shapes_) shapes_ = std::make_unique<PartShapes>(*as_, *info_);
  return *shapes_;
}

struct Planner::Memo {
  ProblemState state;
  PeelRecord record;
  std::optional<std::vector<PeelingPhase>> phases;  // moved out of the plan when an edit drops it
};

Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

namespace {

// Peels `state` (replaying `reuse` where given), then diagnoses or builds the hierarchy. Required
// partitions stuck inside a removed partition make it their target (inseparable.h); the plan is
// solved when that accounts for every required partition peeling left.
PlanResult planWith(const BlockingIndex& index, const ProblemState& state, const std::vector<int>& groupOfPart,
                    const Sections& sections, const PeelReuse* reuse, PeelRecord* record,
                    std::size_t* evaluations = nullptr) {
  PlanResult res;
  PeelingRun run(index, state);
  res.peeling = run.peel(reuse, record);
  if (evaluations) *evaluations = run.evaluations();
  res.solved = run.solved();
  if (!res.solved) {
    res.inseparable = findInseparable(run);
    res.solved = coversRemainingRequired(run, res.inseparable);
  }
  if (!res.solved) {
    std::vector<int> settled;
    for (const InseparableSet& s : res.inseparable) settled.insert(settled.end(), s.stuck.begin(), s.stuck.end());
    res.problems = diagnose(run, settled);
    res.suggestions = suggestFusions(run, res.problems, index.info(), sections);
    return res;
  }
  HierarchyInput in;
  in.peeling = &res.peeling;
  std::vector<const Actor*> actorOf(state.tree.nodes().size(), nullptr);
  for (const PeelingPhase& ph : res.peeling)
    for (const Actor& a : ph.actors) actorOf[a.partition] = &a;
  in.blockersOf = [&](int x) { return actorOf[x] ? run.instanceBlockers(x, actorOf[x]->action) : std::vector<int>{}; };
  for (const PartitionNode& nd : state.tree.nodes())
    if (nd.alive && nd.required && nd.id != PartitionTree::kRoot) in.required.push_back(nd.id);
  // Alg. 4.4 starts from the targets as from required partitions: they and their blockers stay.
  for (const InseparableSet& s : res.inseparable) in.required.push_back(s.target);
  in.tree = &state.tree;
  in.groupOfPart = &groupOfPart;
  buildHierarchy(in, res);
  return res;
}

}  // namespace

PlanResult Planner::planState(const ProblemState& state) const { return planWith(index_, state, groupOfPart_, sections_, nullptr, nullptr); }

const PlanResult& Planner::plan() {
  if (cached_) return *cached_;
  computePlan();
  // Issue 21: a first plan must not be stuck because of the file's structure. Each round
  // dissolves at least one imported partition, so this ends.
  while (!cached_->solved) {
    const std::vector<int> ids = importedPartitionsToDissolve(state_.tree, *cached_);
    if (ids.empty()) break;
    dissolve(ids);
    computePlan();
  }
  cached_->dissolved = dissolved_;
  return *cached_;
}

void Planner::computePlan() {
  auto memo = std::make_unique<Memo>();
  if (memo_ && memo_->phases) {
    const std::vector<char> changed = changedPartitions(memo_->state, state_);
    const PeelReuse reuse{&*memo_->phases, &memo_->record, &changed};
    cached_ = planWith(index_, state_, groupOfPart_, sections_, &reuse, &memo->record, &stats_.evaluations);
    stats_.replayed = true;
  } else {
    cached_ = planWith(index_, state_, groupOfPart_, sections_, nullptr, &memo->record, &stats_.evaluations);
    stats_.replayed = false;
  }
  memo->state = state_;
  memo_ = std::move(memo);
  ++stats_.plans;
}

void Planner::dissolve(const std::vector<int>& ids) {
  std::vector<DissolvedPartition> done = std::move(dissolved_);
  std::vector<int> touched;
  for (int x : ids) {
    const PartitionNode& nd = state_.tree.node(x);
    done.push_back({x, nd.name, nd.parts});
    touched.push_back(x);
    touched.push_back(nd.parent);
    touched.insert(touched.end(), nd.children.begin(), nd.children.end());
  }
  const bool follows = !undo_.empty();
  edit(touched, false, false, [&] {
    for (int x : ids) state_.tree.collapse(x);
  });
  // Undone together with the edit whose plan needed it (and redone with it).
  undo_.back().withPrevious = follows;
  dissolved_ = std::move(done);
}

void Planner::rebase(const StaticInfo& info) {
  if (info.actions.size() != info_->actions.size() || info.shrunkShapes.size() != info_->shrunkShapes.size())
    throw Error("internal error: rebase onto the information of another model");
  info_ = &info;
  index_ = BlockingIndex(*as_, info);
  // shapes_ stays: the shrunk shapes are the same, and a background sweep may be reading them
  // (Workbench::setExtendedMotion) while the plan session rebases.
  cached_.reset();
  memo_.reset();
}

void Planner::invalidate() {
  if (cached_ && memo_ && !memo_->phases) memo_->phases = std::move(cached_->peeling);
  cached_.reset();
}

void Planner::requireValid(int partition, const char* what) const {
  if (!state_.tree.valid(partition)) throw Error(std::string(what) + ": no partition " + std::to_string(partition));
}

template <class F>
void Planner::edit(std::vector<int> touched, bool fixedFlags, bool erasedSet, F&& change) {
  EditRecord r;
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  r.nodesBefore = state_.tree.nodes().size();
  for (int id : touched)
    if (id < static_cast<int>(r.nodesBefore)) r.before.push_back({id, state_.tree.node(id)});
  if (fixedFlags) r.fixedBefore = state_.plannerFixed;
  if (erasedSet) r.erasedBefore = state_.erased;
  try {
    change();
  } catch (...) {
    restore(r, false);  // leave the state as it was
    throw;
  }
  r.nodesAfter = state_.tree.nodes().size();
  for (int id : touched)
    if (id < static_cast<int>(std::min(r.nodesAfter, r.nodesBefore))) r.after.push_back({id, state_.tree.node(id)});
  for (std::size_t id = r.nodesBefore; id < r.nodesAfter; ++id)
    r.after.push_back({static_cast<int>(id), state_.tree.node(static_cast<int>(id))});
  if (fixedFlags) r.fixedAfter = state_.plannerFixed;
  if (erasedSet) r.erasedAfter = state_.erased;
  undo_.push_back(std::move(r));
  redo_.clear();
  dissolved_.clear();
  invalidate();
}

void Planner::restore(const EditRecord& r, bool forward) {
  const auto& nodes = forward ? r.after : r.before;
  if (forward) state_.tree.truncate(std::max(r.nodesAfter, state_.tree.nodes().size()));
  for (const auto& [id, n] : nodes) state_.tree.setNode(id, n);
  state_.tree.truncate(forward ? r.nodesAfter : r.nodesBefore);
  const auto& fixed = forward ? r.fixedAfter : r.fixedBefore;
  if (fixed) state_.plannerFixed = *fixed;
  const auto& erased = forward ? r.erasedAfter : r.erasedBefore;
  if (erased) state_.erased = *erased;
  invalidate();
}

bool Planner::undo() {
  if (undo_.empty()) return false;
  for (bool more = true; more && !undo_.empty();) {
    more = undo_.back().withPrevious;
    restore(undo_.back(), false);
    redo_.push_back(std::move(undo_.back()));
    undo_.pop_back();
  }
  dissolved_.clear();
  return true;
}

bool Planner::redo() {
  if (redo_.empty()) return false;
  do {
    restore(redo_.back(), true);
    undo_.push_back(std::move(redo_.back()));
    redo_.pop_back();
  } while (!redo_.empty() && redo_.back().withPrevious);
  dissolved_.clear();
  return true;
}

void Planner::setRequired(int partition, bool required) {
  requireValid(partition, "required");
  if (partition == PartitionTree::kRoot) throw Error("required: P0 is the whole assembly");
  edit({partition}, false, false, [&] { state_.tree.node(partition).required = required; });
}

void Planner::setPlannerFixed(int part, bool fixed) {
  if (part < 0 || part >= static_cast<int>(as_->parts.size())) throw Error("fixed: no part " + std::to_string(part));
  if (!fixed && info_->fixed[part])
    throw Error("fixed: part " + as_->parts[part].name + " was fixed during preprocessing and has no removal actions");
  edit({}, true, false, [&] { state_.plannerFixed[part] = fixed; });
}

std::vector<ActionKey> Planner::actionsOf(int partition) const {
  requireValid(partition, "actions");
  PeelingRun run(index_, state_);
  return run.actionKeys(partition);
}

std::optional<ActionKey> Planner::findAction(int partition, ActionType type, const std::vector<Vec3>& dirs) const {
  for (const ActionKey& k : actionsOf(partition)) {
    if (k.type != type) continue;
    bool match = true;
    for (std::size_t v = 0; v < dirs.size() && match; ++v) {
      const Vec3 d = dirs[v].normalized();
      for (int i = 0; i < 3; ++i) match = match && std::abs(k.q[3 * v + i] * 1e-9 - d[i]) < 1e-6;
    }
    if (match) return k;
  }
  return std::nullopt;
}

std::optional<int> Planner::partitionByPartName(const std::string& name) const {
  auto p = as_->findPart(name);
  if (!p) return std::nullopt;
  return state_.tree.leafOf(*p);
}

void Planner::designate(int partition, const Designation& d) {
  requireValid(partition, "designate");
  const auto keys = actionsOf(partition);
  if (std::find(keys.begin(), keys.end(), d.key) == keys.end())
    throw Error("designate: partition " + std::to_string(partition) + " has no such evaluated removal action");
  const int res = info_->params.res;
  if (d.sample && (d.key.type != ActionType::Singular || *d.sample < 0 || *d.sample >= res * res))
    throw Error("designate: sample must be 0.." + std::to_string(res * res - 1) + " of a singular action");
  if (d.stop && (d.key.type != ActionType::Dual || *d.stop < 0 || *d.stop >= info_->params.stops))
    throw Error("designate: stop must be 0.." + std::to_string(info_->params.stops - 1) + " of a dual action");
  edit({partition}, false, false, [&] { state_.tree.node(partition).designated = d; });
}

void Planner::clearDesignation(int partition) {
  requireValid(partition, "designate");
  edit({partition}, false, false, [&] { state_.tree.node(partition).designated.reset(); });
}

std::vector<int> Planner::fusableParts(const std::vector<int>& partitions) const {
  for (int p : partitions) requireValid(p, "fuse");
  std::vector<int> parts = state_.tree.partsOf(partitions);
  const auto crossing = crossingPair(sections_, parts);
  if (crossing.first >= 0) throw Error("fuse: " + crossingSentence(*as_, info_->separator, crossing));
  return parts;
}

int Planner::fuse(const std::vector<int>& partitions) {
  fusableParts(partitions);
  std::vector<int> touched = partitions;
  if (!partitions.empty()) touched.push_back(state_.tree.node(partitions[0]).parent < 0 ? 0 : state_.tree.node(partitions[0]).parent);
  int id = -1;
  edit(touched, false, false, [&] { id = state_.tree.fuse(partitions); });
  return id;
}

std::vector<int> Planner::fuseLike(const std::vector<int>& partitions) {
  const std::vector<int> parts = fusableParts(partitions);
  const PartitionTree& t = state_.tree;
  // The partition holding exactly `set` (sorted), or −1.
  auto holding = [&](std::vector<int> set) {
    std::sort(set.begin(), set.end());
    for (int x = t.leafOf(set[0]); x > PartitionTree::kRoot; x = t.node(x).parent) {
      if (t.node(x).parts.size() < set.size()) continue;
      return t.node(x).parts == set ? x : -1;
    }
    return -1;
  };
  std::vector<std::vector<int>> groups{partitions};
  for (const std::vector<int>& copy : constellationCopies(*as_, parts)) {
    std::vector<int> ids;
    std::size_t at = 0;
    for (int x : partitions) {  // the copy's image of each template partition
      const std::size_t n = t.node(x).parts.size();
      ids.push_back(holding(std::vector<int>(copy.begin() + long(at), copy.begin() + long(at + n))));
      at += n;
    }
    const bool siblings = std::all_of(ids.begin(), ids.end(), [&](int y) { return y > 0 && t.node(y).parent == t.node(ids[0]).parent; });
    if (siblings && crossingPair(sections_, copy).first < 0) groups.push_back(std::move(ids));
  }
  std::vector<int> touched;
  for (const auto& g : groups) {
    touched.insert(touched.end(), g.begin(), g.end());
    touched.push_back(std::max(0, t.node(g[0]).parent));
  }
  std::vector<int> fused;
  edit(touched, false, false, [&] {
    for (const auto& g : groups) fused.push_back(state_.tree.fuse(g));
  });
  return fused;
}

void Planner::collapse(int partition) {
  requireValid(partition, "collapse");
  std::vector<int> touched = state_.tree.node(partition).children;
  touched.push_back(partition);
  if (state_.tree.node(partition).parent >= 0) touched.push_back(state_.tree.node(partition).parent);
  edit(touched, false, false, [&] { state_.tree.collapse(partition); });
}

void Planner::flatten(int partition) {
  requireValid(partition, "flatten");
  edit(state_.tree.subtree(partition), false, false, [&] { state_.tree.flatten(partition); });
}

void Planner::collapseImported() {
  std::vector<int> ids, touched;
  for (const PartitionNode& nd : state_.tree.nodes())
    if (nd.alive && nd.id != PartitionTree::kRoot && !nd.name.empty()) {
      ids.push_back(nd.id);
      touched.push_back(nd.parent);
      touched.insert(touched.end(), nd.children.begin(), nd.children.end());
    }
  if (ids.empty()) return;
  touched.insert(touched.end(), ids.begin(), ids.end());
  edit(touched, false, false, [&] {
    for (int x : ids) state_.tree.collapse(x);
  });
}

void Planner::setExtendedMotion(int partition, const std::vector<Vec3>& legs) {
  requireValid(partition, "extended motion");
  setExtendedMotion(partition, legs, extendedBlockers(shapes(), state_.tree.node(partition).parts, legs));
}

void Planner::setExtendedMotion(int partition, const std::vector<Vec3>& legs, std::vector<int> blockers) {
  requireValid(partition, "extended motion");
  if (legs.empty()) throw Error("extended motion needs at least one translation");
  for (const Vec3& v : legs)
    if (!v.allFinite() || v.squaredNorm() == 0) throw Error("extended motion: every translation must be finite and non-zero");
  std::sort(blockers.begin(), blockers.end());
  edit({partition}, false, false, [&] {
    PartitionNode& nd = state_.tree.node(partition);
    nd.extendedLegs = legs;
    nd.extendedBlockers = std::move(blockers);
  });
}

void Planner::clearExtendedMotion(int partition) {
  requireValid(partition, "extended motion");
  edit({partition}, false, false, [&] {
    PartitionNode& nd = state_.tree.node(partition);
    nd.extendedLegs.reset();
    nd.extendedBlockers.clear();
  });
}

void Planner::eraseRelation(int partition, const ActionKey& key, int blockerPartition) {
  requireValid(partition, "erase relation");
  requireValid(blockerPartition, "erase relation");
  const PartitionNode& x = state_.tree.node(partition);
  const PartitionNode& b = state_.tree.node(blockerPartition);
  std::set<int> blockerParts(b.parts.begin(), b.parts.end());
  std::vector<ErasedRelation> add;
  for (int p : x.parts) {
    std::vector<int> positive;
    if (key.type == ActionType::Extended) {
      positive = x.extendedBlockers;
    } else if (auto idx = index_.find(p, key)) {
      const PartActions& pa = info_->actions[p];
      if (key.type == ActionType::Singular) {
        for (const auto& r : pa.singular[*idx].blockers) positive.push_back(r.part);
      } else {
        for (const auto& r : pa.dual[*idx].primaryBlockers) positive.push_back(r.part);
        for (const auto& r : pa.dual[*idx].secondaryBlockers) positive.push_back(r.part);
      }
    }
    for (int q : positive)
      if (blockerParts.count(q) && !std::binary_search(state_.erased.begin(), state_.erased.end(), ErasedRelation{p, key, q}))
        add.push_back({p, key, q});
  }
  if (add.empty()) throw Error("erase relation: partition " + std::to_string(blockerPartition) +
                               " does not block that action of partition " + std::to_string(partition) + " (or it is erased already)");
  edit({}, false, true, [&] {
    state_.erased.insert(state_.erased.end(), add.begin(), add.end());
    std::sort(state_.erased.begin(), state_.erased.end());
    state_.erased.erase(std::unique(state_.erased.begin(), state_.erased.end()), state_.erased.end());
  });
}

void Planner::setState(const ProblemState& s) {
  if (s.tree.partCount() != static_cast<int>(as_->parts.size()) || s.plannerFixed.size() != as_->parts.size())
    throw Error("problem state is for a model with a different number of parts");
  std::vector<int> touched;
  for (std::size_t id = 0; id < std::max(state_.tree.nodes().size(), s.tree.nodes().size()); ++id)
    touched.push_back(static_cast<int>(id));
  edit(touched, true, true, [&] { state_ = s; });
}

ExplosionLayout Planner::explosion(const ExplosionParams& params) {
  const PlanResult& p = plan();
  ExplosionInput in;
  in.plan = &p;
  for (const SequenceStep& s : p.sequence) {
    Aabb b;
    for (int q : state_.tree.node(s.partition).parts) b.extend(index_.partBox(q));
    in.boxes[s.partition] = b;
    in.parts[s.partition] = state_.tree.node(s.partition).parts;
  }
  in.partCount = static_cast<int>(as_->parts.size());
  for (int q = 0; q < in.partCount; ++q) in.partBoxes.push_back(index_.partBox(q));
  in.bb0 = as_->bbox;
  in.diameter = as_->diameter;
  in.delta = info_->delta;
  return layoutExplosion(in, params);
}

}  // namespace dismantle
