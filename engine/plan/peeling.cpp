#include "engine/plan/peeling.h"

#include <algorithm>
#include <iterator>
#include <limits>

namespace dismantle {
namespace {

void setRange(std::vector<std::uint64_t>& bits, int first, int last) {
  for (int k = first; k <= last;) {
    const int w = k >> 6, b = k & 63;
    const int n = std::min(64 - b, last - k + 1);
    const std::uint64_t m = n == 64 ? ~std::uint64_t{0} : (((std::uint64_t{1} << n) - 1) << b);
    bits[w] |= m;
    k += n;
  }
}

int firstClear(const std::vector<std::uint64_t>& bits, int limit) {
  for (std::size_t w = 0; w < bits.size(); ++w)
    if (~bits[w]) {
      const int k = static_cast<int>(w) * 64 + __builtin_ctzll(~bits[w]);
      return k < limit ? k : -1;
    }
  return -1;
}

// The clear sample nearest the centre of the res×res frustum (lowest k on ties).
int chooseSample(SampleMask blocked, int res) {
  const int c = centreSample(res);
  if (!((blocked >> c) & 1)) return c;
  int best = -1, bestD = std::numeric_limits<int>::max();
  const int ci = c % res, cj = c / res;
  for (int k = 0; k < res * res; ++k) {
    if ((blocked >> k) & 1) continue;
    const int di = k % res - ci, dj = k / res - cj, d = di * di + dj * dj;
    if (d < bestD) best = k, bestD = d;
  }
  return best;
}

}  // namespace

double exitDistance(const Aabb& box, const Aabb& bb, const Vec3& d) {
  double best = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (d[a] > 1e-12) best = std::min(best, std::max(0.0, (bb.hi[a] - box.lo[a]) / d[a]));
    if (d[a] < -1e-12) best = std::min(best, std::max(0.0, (box.hi[a] - bb.lo[a]) / -d[a]));
  }
  return best;
}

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

Aabb PeelingRun::partitionBox(int x) const {
  Aabb b;
  for (int q : tree().node(x).parts) b.extend(index_->partBox(q));
  return b;
}

const Aabb& PeelingRun::partitionBoxCached(int x) const {
  if (!boxCache_[x]) boxCache_[x] = partitionBox(x);
  return *boxCache_[x];
}

std::vector<ActionKey> PeelingRun::actionKeys(int x) const {
  std::vector<ActionKey> keys;
  for (const PartitionAction& a : actionsOf(x).actions) keys.push_back(a.key());
  return keys;
}

bool PeelingRun::hasAnyAction(int x) const { return tree().node(x).extendedLegs || !actionsOf(x).actions.empty(); }

const PeelingRun::NodeActions& PeelingRun::actionsOf(int x) const {
  if (actionCache_[x]) return *actionCache_[x];
  NodeActions& out = actionCache_[x].emplace();
  if (fixedNode_[x]) return out;  // fixed parts have no actions (§3.3.1), nor anything containing one
  const auto& parts = tree().node(x).parts;
  if (parts.empty()) return out;
  for (const PartActionRef& r : index_->actionsOf(parts[0])) {
    const int begin = static_cast<int>(out.more.size());
    bool all = true;
    for (std::size_t k = 1; k < parts.size() && all; ++k) {
      auto idx = index_->find(parts[k], r.key);
      if (idx) out.more.push_back({parts[k], *idx});
      else all = false;
    }
    if (all) out.actions.push_back({&r, begin, static_cast<int>(out.more.size())});
    else out.more.resize(begin);
  }
  return out;
}

template <class F>
void PeelingRun::forMembers(int x, const NodeActions& na, const PartitionAction& a, F&& f) const {
  f(Member{tree().node(x).parts[0], a.ref->index});
  for (int k = a.moreBegin; k < a.moreEnd; ++k) f(na.more[k]);
}

bool PeelingRun::isActive(int q, int x) const {
  const int p = pos_[q];
  if (p >= lo_[x] && p <= hi_[x]) return false;  // own part
  const int parent = tree().node(x).parent;
  if (parent != PartitionTree::kRoot && (p < lo_[parent] || p > hi_[parent])) return false;  // outside context
  return removedDepth_[q] <= depth_[parent];
}

bool PeelingRun::erasedRel(int part, const ActionKey& key, int blocker) const {
  if (!hasErased_[part]) return false;
  return std::binary_search(state_->erased.begin(), state_->erased.end(), ErasedRelation{part, key, blocker});
}

bool PeelingRun::singularFree(int x, const NodeActions& na, const PartitionAction& a, const Designation* des,
                              ChosenAction& chosen) const {
  const SampleMask full = fullMask(index_->res());
  const StaticInfo& info = index_->info();
  SampleMask blocked = 0;
  bool all = false;
  forMembers(x, na, a, [&](const Member& m) {
    if (all) return;
    for (const SingularBlocker& b : info.actions[m.part].singular[m.index].blockers) {
      if (!isActive(b.part, x) || erasedRel(m.part, a.key(), b.part)) continue;
      blocked |= b.mask;
      if ((blocked & full) == full) {
        all = true;
        return;
      }
    }
  });
  if (all) return false;
  int sample;
  if (des && des->sample) {
    sample = *des->sample;
    if ((blocked >> sample) & 1) return false;
  } else {
    sample = chooseSample(blocked, index_->res());
  }
  const SingularAction& sa = info.actions[tree().node(x).parts[0]].singular[a.ref->index];
  chosen = ChosenAction{};
  chosen.type = ActionType::Singular;
  chosen.key = a.key();
  chosen.dir = sa.dir;
  chosen.sample = sample;
  chosen.sampleDir = index_->sampleDir(sa.dir, sample);
  chosen.exitDistance = exitDistance(partitionBoxCached(x), index_->assembly().bbox, chosen.sampleDir);
  return true;
}

bool PeelingRun::dualFree(int x, const NodeActions& na, const PartitionAction& a, const Designation* des,
                          ChosenAction& chosen) const {
  const StaticInfo& info = index_->info();
  int limit = index_->stops();  // min over active primary blockers of the first blocked stop
  forMembers(x, na, a, [&](const Member& m) {
    for (const PrimaryBlocker& b : info.actions[m.part].dual[m.index].primaryBlockers)
      if (b.firstBlockedStop < limit && isActive(b.part, x) && !erasedRel(m.part, a.key(), b.part))
        limit = b.firstBlockedStop;
  });
  if (limit <= 0) return false;
  std::vector<std::uint64_t>& covered = covered_;
  covered.assign((limit + 63) / 64, 0);
  forMembers(x, na, a, [&](const Member& m) {
    const DualAction& da = info.actions[m.part].dual[m.index];
    const auto& order = index_->secondaryOrder(m.part, m.index);
    const auto& first = index_->secondaryFirstStop(m.part, m.index);
    for (std::size_t k = 0; k < order.size() && first[k] < limit; ++k) {
      const SecondaryBlocker& sb = da.secondaryBlockers[order[k]];
      if (!isActive(sb.part, x) || erasedRel(m.part, a.key(), sb.part)) continue;
      for (const StopRange& r : sb.stops) {
        if (r.first >= limit) break;
        setRange(covered, std::max(0, r.first), std::min(r.last, limit - 1));
      }
    }
  });
  int stop;
  if (des && des->stop) {
    stop = *des->stop;
    if (stop < 0 || stop >= limit || ((covered[stop >> 6] >> (stop & 63)) & 1)) return false;
  } else {
    stop = firstClear(covered, limit);
    if (stop < 0) return false;
  }
  const DualAction& da = info.actions[tree().node(x).parts[0]].dual[a.ref->index];
  chosen = ChosenAction{};
  chosen.type = ActionType::Dual;
  chosen.key = a.key();
  chosen.primary = da.primary;
  chosen.secondary = da.secondary;
  chosen.stop = stop;
  const Vec3 shift = da.primary * (stop * index_->delta());
  chosen.exitDistance = stop * index_->delta() +
                        exitDistance(partitionBoxCached(x).translated(shift), index_->assembly().bbox, da.secondary);
  return true;
}

bool PeelingRun::extendedFree(int x, ChosenAction& chosen) const {
  const PartitionNode& nd = tree().node(x);
  const ActionKey key = extendedKey();
  for (int q : nd.extendedBlockers) {
    if (!isActive(q, x)) continue;
    bool erased = true;  // erased only if erased for every part of x that the relation came from
    for (int p : nd.parts) erased = erased && erasedRel(p, key, q);
    if (!erased) return false;
  }
  chosen = ChosenAction{};
  chosen.type = ActionType::Extended;
  chosen.key = key;
  chosen.legs = *nd.extendedLegs;
  Aabb box = partitionBoxCached(x);
  double travelled = 0;
  for (std::size_t k = 0; k + 1 < chosen.legs.size(); ++k) {
    box = box.translated(chosen.legs[k]);
    travelled += chosen.legs[k].norm();
  }
  chosen.exitDistance = travelled + exitDistance(box, index_->assembly().bbox, chosen.legs.back().normalized());
  return true;
}

std::optional<ChosenAction> PeelingRun::evaluate(int x) const {
  const PartitionNode& nd = tree().node(x);
  ChosenAction c;
  if (nd.extendedLegs) {  // extended motions are designated automatically (§3.4.2.1)
    if (nd.extendedLegs->empty() || fixedNode_[x]) return std::nullopt;
    return extendedFree(x, c) ? std::optional<ChosenAction>(c) : std::nullopt;
  }
  const NodeActions& na = actionsOf(x);
  if (nd.designated) {
    for (const PartitionAction& a : na.actions)
      if (a.key() == nd.designated->key) {
        const bool ok = a.key().type == ActionType::Singular ? singularFree(x, na, a, &*nd.designated, c)
                                                             : dualFree(x, na, a, &*nd.designated, c);
        return ok ? std::optional<ChosenAction>(c) : std::nullopt;
      }
    return std::nullopt;
  }
  // Alg. 4.3: the free singular action with the best score (shortest way out of BB0), else the best
  // free dual one (dual chains are only scanned when no singular action is free). Strict comparison
  // keeps the first of equals (static-information order).
  // Typo fixed: the printed dual loop (line 22) stores best_action ← S, the last singular motion;
  // it must be D, the dual motion just scored, which is what `best = c` does below.
  std::optional<ChosenAction> best;
  for (ActionType type : {ActionType::Singular, ActionType::Dual}) {
    for (const PartitionAction& a : na.actions) {
      if (a.key().type != type) continue;
      const bool ok = type == ActionType::Singular ? singularFree(x, na, a, nullptr, c) : dualFree(x, na, a, nullptr, c);
      if (ok && (!best || c.exitDistance < best->exitDistance)) best = c;
    }
    if (best) return best;
  }
  return std::nullopt;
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
