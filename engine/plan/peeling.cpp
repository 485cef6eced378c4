#include "engine/plan/peeling.h"

#include <algorithm>
#include <iterator>

namespace dismantle {

PeelingRun::PeelingRun(const BlockingIndex& index, const ProblemState& state) : index_(&index), state_(&state) {
  const PartitionTree& tree = state.tree;
  const int n = index.partCount();
  const std::size_t nodes = tree.nodes().size();
  fixed_.assign(n, 0);
  hasErased_.assign(n, 0);
  for (int i = 0; i < n; ++i)
    fixed_[i] = index.info().fixed.at(i) || (i < static_cast<int>(state.plannerFixed.size()) && state.plannerFixed[i]);
  for (const ErasedRelation& e : state.erased)
    if (e.part >= 0 && e.part < n) hasErased_[e.part] = 1;
  pos_.assign(n, 0);
  lo_.assign(nodes, 0);
  hi_.assign(nodes, -1);
  depth_.assign(nodes, 0);
  containsRequired_.assign(nodes, 0);
  fixedNode_.assign(nodes, 0);
  // Iterative DFS: leaf numbering, intervals, depth, and bottom-up flags.
  int next = 0;
  std::vector<std::pair<int, std::size_t>> stack{{PartitionTree::kRoot, 0}};
  while (!stack.empty()) {
    auto& [id, child] = stack.back();
    const PartitionNode& nd = tree.node(id);
    if (child == 0) {
      lo_[id] = next;
      if (tree.isLeaf(id)) pos_[nd.parts[0]] = next++;
    }
    if (child < nd.children.size()) {
      const int c = nd.children[child++];
      depth_[c] = depth_[id] + 1;
      stack.push_back({c, 0});
      continue;
    }
    hi_[id] = next - 1;
    containsRequired_[id] = nd.required && id != PartitionTree::kRoot;
    if (tree.isLeaf(id)) fixedNode_[id] = fixed_[nd.parts[0]];
    for (int c : nd.children) {
      containsRequired_[id] |= containsRequired_[c];
      fixedNode_[id] |= fixedNode_[c];
    }
    if (nd.required && id != PartitionTree::kRoot) ++requiredLeft_;
    stack.pop_back();
  }
  removedDepth_.assign(n, 0);
  removedNode_.assign(nodes, 0);
  observedNode_.assign(nodes, 0);
  dirty_.assign(nodes, 0);
  observedOf_.assign(n, -1);
  observedAt_.assign(nodes, -1);
  outOfSync_.assign(nodes, 0);
  actionCache_.resize(nodes);
  boxCache_.resize(nodes);
}

void PeelingRun::observe(int x, int phase, const PeelReuse* reuse) {
  observedNode_[x] = 1;
  observedAt_[x] = phase;
  observedList_.push_back(x);
  for (int q : tree().node(x).parts) observedOf_[q] = x;
  if (tree().node(x).extendedLegs) extendedObserved_.push_back(x);
  // Out of sync: changed inputs, observed in another phase than before, or extended (its blockers
  // are not in the watcher index, so their events are not tracked).
  if (reuse) {
    const auto& before = reuse->record->observedAt;
    const bool samePhase = x < static_cast<int>(before.size()) && before[x] == phase;
    if (!samePhase || (*reuse->changed)[x] || tree().node(x).extendedLegs) setOutOfSync(x);
  }
}

void PeelingRun::setOutOfSync(int x) {
  outOfSync_[x] = 1;
  const StaticInfo& info = index_->info();
  const NodeActions& na = actionsOf(x);
  for (const PartitionAction& a : na.actions)
    forMembers(x, na, a, [&](const Member& m) {
      if (a.key().type == ActionType::Singular) {
        for (const auto& b : info.actions[m.part].singular[m.index].blockers) watched_[b.part] = 1;
      } else {
        const DualAction& da = info.actions[m.part].dual[m.index];
        for (const auto& b : da.primaryBlockers) watched_[b.part] = 1;
        for (const auto& b : da.secondaryBlockers) watched_[b.part] = 1;
      }
    });
}

void PeelingRun::markDirty(int y, std::vector<int>& dirtyList) {
  if (!dirty_[y]) {
    dirty_[y] = 1;
    dirtyList.push_back(y);
  }
}

std::vector<PeelingPhase> PeelingRun::peel(const PeelReuse* reuse, PeelRecord* record) {
  std::vector<PeelingPhase> phases;
  evaluations_ = 0;
  std::vector<int> dirtyList;
  const std::vector<PeelingPhase>* before = reuse ? reuse->phases : nullptr;
  const PeelRecord* beforeRec = reuse ? reuse->record : nullptr;
  const int beforeCount = before ? static_cast<int>(before->size()) : 0;
  // Phase t of the earlier run is known if it ran, or if that run got stuck earlier (then it is empty).
  auto known = [&](int t) { return before && (t < beforeCount || beforeRec->stuck); };
  std::vector<int> eventCtx;  // per part: context of the earlier run's event in this phase, or −1
  if (before) {
    eventCtx.assign(index_->partCount(), -1);
    watched_.assign(index_->partCount(), 0);
  }
  for (int c : tree().node(PartitionTree::kRoot).children) {
    observe(c, 0, reuse);
    markDirty(c, dirtyList);
  }
  constexpr int kMatched = -2;
  if (record) {
    record->eventStart.assign(1, 0);
    record->events.clear();
    record->stuck = false;
  }
  int t = 0;
  for (; requiredLeft_ > 0; ++t) {
    // Alg. 4.2, first stage: every observed partition that may have changed since it was last
    // found blocked (extended ones each phase: their blockers are not in the watcher index).
    // In sync partitions take their outcome from the earlier run instead.
    for (int x : extendedObserved_)
      if (!removedNode_[x]) markDirty(x, dirtyList);
    std::sort(dirtyList.begin(), dirtyList.end());
    PeelingPhase phase;
    const bool replay = known(t);
    for (int x : dirtyList) {
      dirty_[x] = 0;
      if (removedNode_[x] || !observedNode_[x]) continue;
      if (replay && !outOfSync_[x]) continue;
      ++evaluations_;
      if (auto c = evaluate(x)) phase.actors.push_back({x, std::move(*c)});
    }
    dirtyList.clear();
    if (replay && t < beforeCount) {
      const std::size_t evaluated = phase.actors.size();
      const int nodes = static_cast<int>(observedNode_.size());
      for (const Actor& a : (*before)[t].actors)
        if (a.partition < nodes && !outOfSync_[a.partition] && observedNode_[a.partition] && !removedNode_[a.partition])
          phase.actors.push_back(a);
      if (evaluated && evaluated < phase.actors.size())
        std::inplace_merge(phase.actors.begin(), phase.actors.begin() + evaluated, phase.actors.end(),
                           [](const Actor& l, const Actor& r) { return l.partition < r.partition; });
    }
    if (phase.actors.empty()) {
      if (record) record->stuck = true;
      break;
    }
    // Second stage: remove the actors, observe their children that contain required partitions,
    // and wake the partitions that had a part of an actor among their blockers.
    for (const Actor& a : phase.actors) {
      const PartitionNode& nd = tree().node(a.partition);
      removedNode_[a.partition] = 1;
      if (nd.required) --requiredLeft_;
      for (int q : nd.parts) removedDepth_[q] = depth_[a.partition];
      if (record)
        for (int q : nd.parts) record->events.push_back({q, nd.parent});
    }
    if (record) record->eventStart.push_back(static_cast<int>(record->events.size()));
    // Replay: a part whose removal event (part, context) differs from the earlier run's in this
    // phase may be present for one run and not the other; every partition watching it goes out of
    // sync (and is evaluated from the next phase on).
    const bool replayNext = known(t + 1);
    if (replayNext) {
      auto diverge = [&](int q) {
        auto [w0, w1] = index_->watchers(q);
        for (const int* w = w0; w != w1; ++w) {
          const int y = observedOf_[*w];
          if (y >= 0 && !removedNode_[y] && !outOfSync_[y]) {
            setOutOfSync(y);
            markDirty(y, dirtyList);
          }
        }
      };
      const bool hasBefore = t < beforeCount;
      if (hasBefore)
        for (int e = beforeRec->eventStart[t]; e < beforeRec->eventStart[t + 1]; ++e)
          eventCtx[beforeRec->events[e].first] = beforeRec->events[e].second;
      for (const Actor& a : phase.actors) {
        const PartitionNode& nd = tree().node(a.partition);
        for (int q : nd.parts) {
          if (eventCtx[q] == nd.parent) eventCtx[q] = kMatched;
          else diverge(q);
        }
      }
      if (hasBefore)
        for (int e = beforeRec->eventStart[t]; e < beforeRec->eventStart[t + 1]; ++e) {
          const int q = beforeRec->events[e].first;
          if (eventCtx[q] != kMatched) diverge(q);
          eventCtx[q] = -1;
        }
      for (const Actor& a : phase.actors)
        for (int q : tree().node(a.partition).parts) eventCtx[q] = -1;
    }
    for (const Actor& a : phase.actors) {
      const PartitionNode& nd = tree().node(a.partition);
      for (int c : nd.children)
        if (containsRequired_[c]) {
          observe(c, t + 1, reuse);
          markDirty(c, dirtyList);
        }
      for (int q : nd.parts) {
        // In sync partitions need no wake while the earlier run knows their outcome: then only
        // parts that block an out-of-sync partition matter.
        if (replayNext && !watched_[q]) continue;
        auto [w0, w1] = index_->watchers(q);
        for (const int* w = w0; w != w1; ++w) {
          const int y = observedOf_[*w];
          if (y >= 0 && !removedNode_[y] && (!replayNext || outOfSync_[y])) markDirty(y, dirtyList);
        }
      }
    }
    phases.push_back(std::move(phase));
  }
  observedList_.erase(std::remove_if(observedList_.begin(), observedList_.end(), [&](int x) { return removedNode_[x] != 0; }),
                      observedList_.end());
  extendedObserved_.erase(std::remove_if(extendedObserved_.begin(), extendedObserved_.end(),
                                         [&](int x) { return removedNode_[x] != 0; }),
                          extendedObserved_.end());
  for (int x : dirtyList) dirty_[x] = 0;
  if (record) record->observedAt = observedAt_;
  return phases;
}

std::vector<char> changedPartitions(const ProblemState& before, const ProblemState& now) {
  const auto& a = before.tree.nodes();
  const auto& b = now.tree.nodes();
  std::vector<char> changed(b.size(), 0);
  // A node's own inputs: parts, parent, designation, extended motion (not `required` nor
  // `children`: those change only what is observed, which replay compares by phase).
  std::vector<char> partsChanged(b.size(), 0);
  for (std::size_t id = 0; id < b.size(); ++id) {
    const PartitionNode& n = b[id];
    if (!n.alive) continue;
    if (id >= a.size() || !a[id].alive) {
      changed[id] = partsChanged[id] = 1;
      continue;
    }
    const PartitionNode& o = a[id];
    partsChanged[id] = o.parts != n.parts;
    changed[id] = partsChanged[id] || o.parent != n.parent || o.designated != n.designated ||
                  o.extendedLegs != n.extendedLegs || o.extendedBlockers != n.extendedBlockers;
  }
  // The context of a partition is its parent's parts.
  for (std::size_t id = 0; id < b.size(); ++id)
    if (b[id].alive && b[id].parent >= 0 && partsChanged[b[id].parent]) changed[id] = 1;
  // Fixed flags and erased relations of a part change every partition containing it.
  auto touchPart = [&](int q) {
    if (q < 0 || q >= now.tree.partCount()) return;
    for (int id = now.tree.leafOf(q); id >= 0; id = b[id].parent) changed[id] = 1;
  };
  const std::size_t parts = std::max(before.plannerFixed.size(), now.plannerFixed.size());
  for (std::size_t q = 0; q < parts; ++q) {
    const bool f0 = q < before.plannerFixed.size() && before.plannerFixed[q];
    const bool f1 = q < now.plannerFixed.size() && now.plannerFixed[q];
    if (f0 != f1) touchPart(static_cast<int>(q));
  }
  std::vector<ErasedRelation> diff;
  std::set_symmetric_difference(before.erased.begin(), before.erased.end(), now.erased.begin(), now.erased.end(),
                                std::back_inserter(diff));
  for (const ErasedRelation& e : diff) touchPart(e.part);
  return changed;
}

}  // namespace dismantle
