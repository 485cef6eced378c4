// The workbench's planning commands (SPEC §1.4, §4; thesis §4.2.2): every edit goes to the
// engine's Planner, is undoable there, and the plan is recomputed at once (the view and the
// Plan panel read it the same frame). An edit the planner refuses leaves the state unchanged
// and says why in the log.
#include <algorithm>
#include <utility>

#include "engine/core/error.h"
#include "engine/plan/extended_motion.h"
#include "engine/plan/plan_text.h"
#include "engine/plan/suggestions.h"
#include "ui/workbench/scene_composition.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {

bool Workbench::planEdit(const std::string& what, const std::function<void(Planner&)>& change) {
  return planEditFrom(facts(), what, change);
}

bool Workbench::planEditFrom(DocumentFacts before, const std::string& what, const std::function<void(Planner&)>& change) {
  if (!doc_.plan) {
    log(LogEntry::Level::Warning, what + ": the plan needs static information; preprocess first");
    return false;
  }
  try {
    change(doc_.plan->planner());
  } catch (const std::exception& e) {
    log(LogEntry::Level::Error, what + ": " + e.what());
    return false;
  }
  afterPlanEdit();
  recordEdit(what, std::move(before));  // after the replan: with what the planner dissolved for it
  return true;
}

void Workbench::afterPlanEdit() {
  // Partitions may have been fused or deleted: keep only the selected ones that still exist.
  const PartitionTree& t = doc_.plan->planner().tree();
  std::erase_if(selectedPartitions_, [&](int x) { return !t.valid(x); });
  keepFocusValid();
  doc_.modified = true;
  sceneDirty_ = true;
  ++planEdits_;
  replan();
}

void Workbench::replan() {
  if (!doc_.plan) return;
  const PlanResult& plan = doc_.plan->plan();
  if (!plan.dissolved.empty()) {
    // Issue 21: the planner dissolved imported partitions (an edit of the tree): say which, and
    // drop selections and a focus on partitions that are gone.
    const PartitionTree& t = doc_.plan->planner().tree();
    std::erase_if(selectedPartitions_, [&](int x) { return !t.valid(x); });
    keepFocusValid();
    std::string line;
    for (const DissolvedPartition& d : plan.dissolved) line += (line.empty() ? "" : "; ") + dissolvedSentence(d);
    if (line != lastDissolvedLine_) log(LogEntry::Level::Info, line);
    lastDissolvedLine_ = line;
    sceneDirty_ = true;
  }
  const auto& nodes = doc_.plan->planner().tree().nodes();
  if (std::none_of(nodes.begin(), nodes.end(), [](const PartitionNode& n) { return n.alive && n.required; })) return;
  char line[160];
  std::snprintf(line, sizeof line, "plan: %s, %zu steps in %zu phases", plan.solved ? "solved" : "not solved",
                plan.sequence.size(), plan.phases.size());
  if (line != lastPlanLine_) log(plan.solved ? LogEntry::Level::Info : LogEntry::Level::Warning, line);
  lastPlanLine_ = line;
}

void Workbench::startPlanner() {
  // The edits of the planner being replaced, or of the document before it was meshed again.
  std::optional<ProblemState> previous = std::exchange(carriedState_, std::nullopt);
  if (doc_.plan && int(doc_.plan->assembly().parts.size()) == doc_.partCount()) previous = doc_.plan->planner().state();
  // The planner owned the required marks: the next one starts from them if the edits do not fit.
  if (doc_.plan) doc_.required = doc_.plan->requiredParts();
  // A first planner is the document's baseline: edits made before it cannot be restored onto it.
  if (!doc_.plan && !previous) {
    history_.clear();
    if (doc_.modified) history_.forgetSaved();  // marked before it: undo never makes it unmodified
  }
  tasks_.sweep.reset();  // it reads the planner being replaced
  doc_.plan = std::make_unique<PlanSession>(doc_.assembly, doc_.info);
  explosions_->clear();
  Planner& planner = doc_.plan->planner();
  bool restored = false;
  if (previous) {
    try {
      planner.setState(*previous);  // the edits survive re-preprocessing when they still fit
      restored = true;
    } catch (const std::exception& e) {
      log(LogEntry::Level::Warning,
          std::string("the previous edits do not fit the new static information: ") + e.what());
    }
  }
  if (!restored) {
    for (int p = 0; p < doc_.partCount(); ++p)
      if (doc_.required[std::size_t(p)]) planner.setRequired(planner.tree().leafOf(p), true);
    for (int p = 0; p < doc_.partCount(); ++p)
      if (doc_.listedFixed(p) && !doc_.info->fixed[std::size_t(p)]) planner.setPlannerFixed(p, true);
  }
  keepFocusValid();
  syncPartitionSelection();
  if (!pendingWorkspace_.empty()) applyPendingWorkspace();
  if (starter_) applyStarter();
  lastPlanLine_.clear();
  sceneDirty_ = true;
  ++planEdits_;
  if (!hint_.empty() && hintEdits_ == ~0ull) hintEdits_ = planEdits_;  // shown until the next edit
  replan();
}

void Workbench::addSelectedPartition(int x) {
  if (std::find(selectedPartitions_.begin(), selectedPartitions_.end(), x) == selectedPartitions_.end())
    selectedPartitions_.push_back(x);
}

void Workbench::syncPartitionSelection() {
  if (!doc_.plan) return;
  selectedPartitions_.clear();
  // A click selects the child of the focus holding the part (§4.2.2); parts outside it select none.
  for (int p : selection_)
    if (const int x = partitionInFocus(p); x >= 0) addSelectedPartition(x);
}

void Workbench::selectPartition(int x, bool additive) {
  if (!doc_.plan || !doc_.plan->planner().tree().valid(x)) return;
  if (!additive) selectedPartitions_.clear();
  auto it = std::find(selectedPartitions_.begin(), selectedPartitions_.end(), x);
  if (it != selectedPartitions_.end() && additive)
    selectedPartitions_.erase(it);
  else if (it == selectedPartitions_.end())
    selectedPartitions_.push_back(x);
  selection_.clear();
  for (int y : selectedPartitions_)
    for (int q : doc_.plan->planner().tree().node(y).parts)
      if (std::find(selection_.begin(), selection_.end(), q) == selection_.end()) selection_.push_back(q);
  sceneDirty_ = true;
}

int Workbench::editedPartition() const { return selectedPartitions_.size() == 1 ? selectedPartitions_.front() : -1; }

void Workbench::setPartitionRequired(int x, bool on) {
  planEdit("required", [&](Planner& p) { p.setRequired(x, on); });
}

void Workbench::designate(int x, const Designation& d) {
  planEdit("designate", [&](Planner& p) { p.designate(x, d); });
}

void Workbench::clearDesignation(int x) {
  planEdit("clear designation", [&](Planner& p) { p.clearDesignation(x); });
}

bool Workbench::fusePartitions(const std::vector<int>& ids) {
  int fused = -1;
  if (!planEdit("fuse", [&](Planner& p) { fused = p.fuse(ids); })) return false;
  selectPartition(fused, false);
  log(LogEntry::Level::Info, "fused into " + doc_.plan->label(fused));
  return true;
}

bool Workbench::fusePartitionsLike(const std::vector<int>& ids) {
  std::vector<int> fused;
  if (!planEdit("fuse like", [&](Planner& p) { fused = p.fuseLike(ids); })) return false;
  selectPartition(fused.front(), false);
  log(LogEntry::Level::Info, "fused into " + doc_.plan->label(fused.front()) + " and " + std::to_string(fused.size() - 1) +
                                 (fused.size() == 2 ? " copy" : " copies"));
  return true;
}

bool Workbench::fuseSuggestion(std::size_t i) {
  if (!doc_.plan || i >= doc_.plan->plan().suggestions.size()) {
    log(LogEntry::Level::Warning, "fuse suggestion: the plan has no suggestion " + std::to_string(i + 1));
    return false;
  }
  return fusePartitions(doc_.plan->plan().suggestions[i].fused());
}

void Workbench::previewSuggestion(int i) {
  if (i == previewedSuggestion_) return;
  previewedSuggestion_ = i;
  sceneDirty_ = true;
}

bool Workbench::fuseAllSuggestions() {
  if (!doc_.plan || doc_.plan->plan().suggestions.empty()) {
    log(LogEntry::Level::Warning, "fuse all suggestions: the plan has none");
    return false;
  }
  std::size_t fused = 0;
  if (!planEdit("fuse all suggestions", [&](Planner& p) { fused = fuseSuggestions(p).size(); })) return false;
  log(LogEntry::Level::Info, "fused " + std::to_string(fused) + (fused == 1 ? " suggestion; the plan is " : " suggestions; the plan is ") +
                                 (doc_.plan->plan().solved ? "solved" : "still not solved"));
  return fused > 0;
}

void Workbench::collapsePartition(int x) {
  const int parent = doc_.plan ? doc_.plan->planner().tree().node(x).parent : -1;
  if (planEdit("collapse", [&](Planner& p) { p.collapse(x); }) && parent > 0) selectPartition(parent, false);
}

void Workbench::flattenPartition(int x) {
  // Issue 21 (the vise): flattening a partition that holds only parts changes nothing; say so
  // and what would, instead of an edit that does nothing.
  if (const std::string why = nothingToFlatten(x); !why.empty()) {
    log(LogEntry::Level::Warning, "flatten: " + why);
    return;
  }
  planEdit("flatten", [&](Planner& p) { p.flatten(x); });
}

std::string Workbench::nothingToFlatten(int x) const {
  if (!doc_.plan) return {};
  const PartitionTree& t = doc_.plan->planner().tree();
  if (!t.valid(x) || t.isLeaf(x)) return {};
  const auto& kids = t.node(x).children;
  if (!std::all_of(kids.begin(), kids.end(), [&](int c) { return t.isLeaf(c); })) return {};
  std::string why = doc_.plan->label(x) + " holds only parts already, nothing to flatten";
  if (x == PartitionTree::kRoot) return why;
  why += "; Collapse releases them into its parent";
  // A partition the planner fused from unity pairs (§3.4.1.1): say why it exists.
  const auto& parts = t.node(x).parts;
  const auto& unities = doc_.plan->info().unities;
  const bool unity = t.node(x).name.empty() && std::any_of(unities.begin(), unities.end(), [&](const auto& u) {
    return std::binary_search(parts.begin(), parts.end(), u.first) && std::binary_search(parts.begin(), parts.end(), u.second);
  });
  if (unity) why += " (the planner fused them because no evaluated motion separates them: a unity, §3.4.1.1)";
  return why;
}

void Workbench::setExplosion(bool on) {
  if (on) setAnimation(false);  // one preview at a time
  explosion_ = on;
  sceneDirty_ = true;
  fitView(false);
}

void Workbench::setExtendedMotion(int x, std::vector<Vec3> legs) {
  if (!doc_.plan || !doc_.plan->planner().tree().valid(x) || x == PartitionTree::kRoot) return;
  PlanSession* session = doc_.plan.get();
  const PartShapes& shapes = session->planner().shapes();  // built here, on the main thread
  const std::vector<int> parts = session->planner().tree().node(x).parts;
  auto blockers = std::make_shared<std::vector<int>>();
  tasks_.sweep.reset();  // joins a previous sweep first
  tasks_.sweep = std::make_unique<BackgroundTask>(
      "Sweeping " + session->label(x), tasks_.queue,
      [&shapes, parts, legs, blockers](TaskContext&) { *blockers = extendedBlockers(shapes, parts, legs); },
      [this, session, x, legs, blockers](BackgroundTask::Outcome outcome, const std::string& message) {
        if (doc_.plan.get() != session) return;  // the planner was replaced meanwhile
        if (outcome != BackgroundTask::Outcome::Done) {
          log(LogEntry::Level::Error, "extended motion: " + message);
          return;
        }
        planEdit("extended motion", [&](Planner& p) { p.setExtendedMotion(x, legs, *blockers); });
      });
}

void Workbench::clearExtendedMotion(int x) {
  planEdit("clear extended motion", [&](Planner& p) { p.clearExtendedMotion(x); });
}

void Workbench::eraseRelation(int x, const ActionKey& key, int blocker) {
  if (planEdit("erase relation", [&](Planner& p) { p.eraseRelation(x, key, blocker); }))
    log(LogEntry::Level::Info,
        "erased: " + doc_.plan->label(x) + " is no longer blocked by " + doc_.plan->label(blocker));
}

}  // namespace dismantle::ui
