#include "engine/plan/peeling.h"

#include <algorithm>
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
}

Aabb PeelingRun::partitionBox(int x) const {
  Aabb b;
  for (int q : tree().node(x).parts) b.extend(index_->partBox(q));
  return b;
}

std::vector<ActionKey> PeelingRun::actionKeys(int x) const {
  std::vector<ActionKey> keys;
  for (const PartitionAction& a : actionsOf(x)) keys.push_back(a.key);
  return keys;
}

bool PeelingRun::hasAnyAction(int x) const { return tree().node(x).extendedLegs || !actionsOf(x).empty(); }

std::vector<PeelingRun::PartitionAction> PeelingRun::actionsOf(int x) const {
  std::vector<PartitionAction> out;
  if (fixedNode_[x]) return out;  // fixed parts have no actions (§3.3.1), nor anything containing one
  const auto& parts = tree().node(x).parts;
  if (parts.empty()) return out;
  for (const PartActionRef& r : index_->actionsOf(parts[0])) {
    PartitionAction a{r.key, {{parts[0], r.index}}};
    bool all = true;
    for (std::size_t k = 1; k < parts.size() && all; ++k) {
      auto idx = index_->find(parts[k], r.key);
      if (idx) a.members.push_back({parts[k], *idx});
      else all = false;
    }
    if (all) out.push_back(std::move(a));
  }
  return out;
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

bool PeelingRun::singularFree(int x, const PartitionAction& a, const Designation* des, ChosenAction& chosen) const {
  const SampleMask full = fullMask(index_->res());
  SampleMask blocked = 0;
  for (const Member& m : a.members)
    for (const SingularBlocker& b : index_->info().actions[m.part].singular[m.index].blockers) {
      if (!isActive(b.part, x) || erasedRel(m.part, a.key, b.part)) continue;
      blocked |= b.mask;
      if ((blocked & full) == full) return false;
    }
  int sample;
  if (des && des->sample) {
    sample = *des->sample;
    if ((blocked >> sample) & 1) return false;
  } else {
    sample = chooseSample(blocked, index_->res());
  }
  const SingularAction& sa = index_->info().actions[a.members[0].part].singular[a.members[0].index];
  chosen = ChosenAction{};
  chosen.type = ActionType::Singular;
  chosen.key = a.key;
  chosen.dir = sa.dir;
  chosen.sample = sample;
  chosen.sampleDir = index_->sampleDir(sa.dir, sample);
  chosen.exitDistance = exitDistance(partitionBox(x), index_->assembly().bbox, chosen.sampleDir);
  return true;
}

bool PeelingRun::dualFree(int x, const PartitionAction& a, const Designation* des, ChosenAction& chosen) const {
  const StaticInfo& info = index_->info();
  int limit = index_->stops();  // min over active primary blockers of the first blocked stop
  for (const Member& m : a.members)
    for (const PrimaryBlocker& b : info.actions[m.part].dual[m.index].primaryBlockers)
      if (b.firstBlockedStop < limit && isActive(b.part, x) && !erasedRel(m.part, a.key, b.part))
        limit = b.firstBlockedStop;
  if (limit <= 0) return false;
  std::vector<std::uint64_t> covered((limit + 63) / 64, 0);
  for (const Member& m : a.members) {
    const DualAction& da = info.actions[m.part].dual[m.index];
    const auto& order = index_->secondaryOrder(m.part, m.index);
    const auto& first = index_->secondaryFirstStop(m.part, m.index);
    for (std::size_t k = 0; k < order.size() && first[k] < limit; ++k) {
      const SecondaryBlocker& sb = da.secondaryBlockers[order[k]];
      if (!isActive(sb.part, x) || erasedRel(m.part, a.key, sb.part)) continue;
      for (const StopRange& r : sb.stops) {
        if (r.first >= limit) break;
        setRange(covered, std::max(0, r.first), std::min(r.last, limit - 1));
      }
    }
  }
  int stop;
  if (des && des->stop) {
    stop = *des->stop;
    if (stop < 0 || stop >= limit || ((covered[stop >> 6] >> (stop & 63)) & 1)) return false;
  } else {
    stop = firstClear(covered, limit);
    if (stop < 0) return false;
  }
  const DualAction& da = info.actions[a.members[0].part].dual[a.members[0].index];
  chosen = ChosenAction{};
  chosen.type = ActionType::Dual;
  chosen.key = a.key;
  chosen.primary = da.primary;
  chosen.secondary = da.secondary;
  chosen.stop = stop;
  const Vec3 shift = da.primary * (stop * index_->delta());
  chosen.exitDistance = stop * index_->delta() +
                        exitDistance(partitionBox(x).translated(shift), index_->assembly().bbox, da.secondary);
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
  Aabb box = partitionBox(x);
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
  const auto actions = actionsOf(x);
  if (nd.designated) {
    for (const PartitionAction& a : actions)
      if (a.key == nd.designated->key) {
        const bool ok = a.key.type == ActionType::Singular ? singularFree(x, a, &*nd.designated, c)
                                                           : dualFree(x, a, &*nd.designated, c);
        return ok ? std::optional<ChosenAction>(c) : std::nullopt;
      }
    return std::nullopt;
  }
  // Alg. 4.3: the free singular action with the best score (shortest way out of BB0), else the best
  // free dual one. Strict comparison keeps the first of equals (static-information order).
  // Typo fixed: the printed dual loop (line 22) stores best_action ← S, the last singular motion;
  // it must be D, the dual motion just scored, which is what `best = c` does below.
  std::optional<ChosenAction> best;
  for (ActionType type : {ActionType::Singular, ActionType::Dual}) {
    for (const PartitionAction& a : actions) {
      if (a.key.type != type) continue;
      const bool ok = type == ActionType::Singular ? singularFree(x, a, nullptr, c) : dualFree(x, a, nullptr, c);
      if (ok && (!best || c.exitDistance < best->exitDistance)) best = c;
    }
    if (best) return best;
  }
  return std::nullopt;
}

void PeelingRun::observe(int x) {
  observedNode_[x] = 1;
  observedList_.push_back(x);
  if (!dirty_[x]) dirty_[x] = 1;
  for (int q : tree().node(x).parts) observedOf_[q] = x;
  if (tree().node(x).extendedLegs) extendedObserved_.push_back(x);
}

std::vector<PeelingPhase> PeelingRun::peel() {
  std::vector<PeelingPhase> phases;
  for (int c : tree().node(PartitionTree::kRoot).children) observe(c);
  std::vector<int> dirtyList = observedList_;
  while (requiredLeft_ > 0) {
    // Alg. 4.2, first stage: every observed partition that may have changed since it was last
    // found blocked (extended ones each phase: their blockers are not in the watcher index).
    dirtyList.insert(dirtyList.end(), extendedObserved_.begin(), extendedObserved_.end());
    std::sort(dirtyList.begin(), dirtyList.end());
    dirtyList.erase(std::unique(dirtyList.begin(), dirtyList.end()), dirtyList.end());
    PeelingPhase phase;
    for (int x : dirtyList) {
      dirty_[x] = 0;
      if (removedNode_[x] || !observedNode_[x]) continue;
      if (auto c = evaluate(x)) phase.actors.push_back({x, std::move(*c)});
    }
    dirtyList.clear();
    if (phase.actors.empty()) break;
    // Second stage: remove the actors, observe their children that contain required partitions,
    // and wake the partitions that had a part of an actor among their blockers.
    for (const Actor& a : phase.actors) {
      const PartitionNode& nd = tree().node(a.partition);
      removedNode_[a.partition] = 1;
      if (nd.required) --requiredLeft_;
      for (int q : nd.parts) removedDepth_[q] = depth_[a.partition];
    }
    for (const Actor& a : phase.actors) {
      const PartitionNode& nd = tree().node(a.partition);
      for (int c : nd.children)
        if (containsRequired_[c]) {
          observe(c);
          dirtyList.push_back(c);
        }
      for (int q : nd.parts) {
        auto [w0, w1] = index_->watchers(q);
        for (const int* w = w0; w != w1; ++w) {
          const int y = observedOf_[*w];
          if (y >= 0 && !removedNode_[y] && !dirty_[y]) {
            dirty_[y] = 1;
            dirtyList.push_back(y);
          }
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
  return phases;
}

std::vector<int> PeelingRun::partsToPartitions(int x, const std::vector<int>& parts) const {
  const int parent = tree().node(x).parent;
  std::vector<int> out;
  for (int q : parts) out.push_back(tree().childOfAncestorContaining(parent, tree().leafOf(q)));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<int> PeelingRun::instanceBlockers(int x, const ChosenAction& a) const {
  const StaticInfo& info = index_->info();
  const PartitionNode& nd = tree().node(x);
  const int parent = nd.parent;
  auto inContext = [&](int q) {
    const int p = pos_[q];
    if (p >= lo_[x] && p <= hi_[x]) return false;
    return parent == PartitionTree::kRoot || (p >= lo_[parent] && p <= hi_[parent]);
  };
  std::vector<int> parts;
  if (a.type == ActionType::Extended) {
    for (int q : nd.extendedBlockers) {
      bool erased = true;
      for (int p : nd.parts) erased = erased && erasedRel(p, a.key, q);
      if (inContext(q) && !erased) parts.push_back(q);
    }
  } else {
    for (int p : nd.parts) {
      const auto idx = index_->find(p, a.key);
      if (!idx) continue;
      if (a.type == ActionType::Singular) {
        for (const auto& b : info.actions[p].singular[*idx].blockers)
          if (((b.mask >> a.sample) & 1) && inContext(b.part) && !erasedRel(p, a.key, b.part)) parts.push_back(b.part);
      } else {
        const DualAction& da = info.actions[p].dual[*idx];
        for (const auto& b : da.primaryBlockers)
          if (b.firstBlockedStop <= a.stop && inContext(b.part) && !erasedRel(p, a.key, b.part)) parts.push_back(b.part);
        for (const auto& b : da.secondaryBlockers) {
          bool hits = false;
          for (const StopRange& r : b.stops) hits = hits || (r.first <= a.stop && a.stop <= r.last);
          if (hits && inContext(b.part) && !erasedRel(p, a.key, b.part)) parts.push_back(b.part);
        }
      }
    }
  }
  std::vector<int> out = partsToPartitions(x, parts);
  if (parent != PartitionTree::kRoot) out.insert(std::lower_bound(out.begin(), out.end(), parent), parent);
  return out;
}

std::vector<int> PeelingRun::blockingParts(int x, const PartitionAction& a, bool onlyFixed) const {
  const StaticInfo& info = index_->info();
  std::vector<int> parts;
  auto take = [&](int m, int q) {
    if (isActive(q, x) && !erasedRel(m, a.key, q) && (!onlyFixed || fixed_[q])) parts.push_back(q);
  };
  for (const Member& m : a.members) {
    if (a.key.type == ActionType::Singular) {
      for (const auto& b : info.actions[m.part].singular[m.index].blockers) take(m.part, b.part);
    } else {
      const DualAction& da = info.actions[m.part].dual[m.index];
      for (const auto& b : da.primaryBlockers) take(m.part, b.part);
      for (const auto& b : da.secondaryBlockers) take(m.part, b.part);
    }
  }
  return parts;
}

std::vector<Problem::ActionBlockers> PeelingRun::activeBlockers(int x) const {
  std::vector<Problem::ActionBlockers> out;
  const PartitionNode& nd = tree().node(x);
  if (nd.extendedLegs) {
    std::vector<int> parts;
    for (int q : nd.extendedBlockers)
      if (isActive(q, x)) parts.push_back(q);
    out.push_back({extendedKey(), partsToPartitions(x, parts)});
    return out;
  }
  for (const PartitionAction& a : actionsOf(x)) {
    if (nd.designated && !(nd.designated->key == a.key)) continue;
    out.push_back({a.key, partsToPartitions(x, blockingParts(x, a, false))});
  }
  return out;
}

bool PeelingRun::blockedByFixedAlone(int x) const {
  // Re-evaluate the designated (or extended) action as if only fixed parts were present.
  const PartitionNode& nd = tree().node(x);
  const ActionKey key = nd.extendedLegs ? extendedKey() : (nd.designated ? nd.designated->key : ActionKey{});
  if (nd.extendedLegs) {
    for (int q : nd.extendedBlockers)
      if (fixed_[q] && isActive(q, x)) return true;
    return false;
  }
  if (!nd.designated) return false;
  for (const PartitionAction& a : actionsOf(x)) {
    if (!(a.key == key)) continue;
    PeelingRun onlyFixed = *this;
    for (int q = 0; q < index_->partCount(); ++q)
      if (!fixed_[q]) onlyFixed.removedDepth_[q] = std::numeric_limits<int>::max() / 2;
    ChosenAction c;
    const bool ok = a.key.type == ActionType::Singular ? onlyFixed.singularFree(x, a, &*nd.designated, c)
                                                       : onlyFixed.dualFree(x, a, &*nd.designated, c);
    return !ok;
  }
  return false;
}

}  // namespace dismantle
