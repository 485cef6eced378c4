// Queries on a peeling run's current state: the direct blockers of a chosen removal (Alg. 4.4
// input) and the blockers of each action for failure diagnosis (§3.4.3).
#include <algorithm>
#include <limits>

#include "engine/plan/peeling.h"

namespace dismantle {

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

std::vector<int> PeelingRun::blockingParts(int x, const NodeActions& na, const PartitionAction& a, bool onlyFixed) const {
  const StaticInfo& info = index_->info();
  std::vector<int> parts;
  auto take = [&](int m, int q) {
    if (isActive(q, x) && !erasedRel(m, a.key(), q) && (!onlyFixed || fixed_[q])) parts.push_back(q);
  };
  auto member = [&](const Member& m) {
    if (a.key().type == ActionType::Singular) {
      for (const auto& b : info.actions[m.part].singular[m.index].blockers) take(m.part, b.part);
    } else {
      const DualAction& da = info.actions[m.part].dual[m.index];
      for (const auto& b : da.primaryBlockers) take(m.part, b.part);
      for (const auto& b : da.secondaryBlockers) take(m.part, b.part);
    }
  };
  member(Member{tree().node(x).parts[0], a.ref->index});
  for (int k = a.moreBegin; k < a.moreEnd; ++k) member(na.more[k]);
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
  const NodeActions& na = actionsOf(x);
  for (const PartitionAction& a : na.actions) {
    if (nd.designated && !(nd.designated->key == a.key())) continue;
    out.push_back({a.key(), partsToPartitions(x, blockingParts(x, na, a, false))});
  }
  return out;
}

void PeelingRun::blockersAt(int x, const NodeActions& na, const PartitionAction& a, int k, std::vector<int>& parts) const {
  const StaticInfo& info = index_->info();
  const bool singular = a.key().type == ActionType::Singular;
  auto active = [&](const Member& m, int q) { return isActive(q, x) && !erasedRel(m.part, a.key(), q); };
  forMembers(x, na, a, [&](const Member& m) {
    if (singular) {
      for (const SingularBlocker& b : info.actions[m.part].singular[m.index].blockers)
        if (((b.mask >> k) & 1) && active(m, b.part)) parts.push_back(b.part);
      return;
    }
    const DualAction& da = info.actions[m.part].dual[m.index];
    for (const PrimaryBlocker& b : da.primaryBlockers)
      if (b.firstBlockedStop <= k && active(m, b.part)) parts.push_back(b.part);
    for (const SecondaryBlocker& b : da.secondaryBlockers)
      for (const StopRange& r : b.stops)
        if (r.first <= k && k <= r.last && active(m, b.part)) parts.push_back(b.part);
  });
}

bool PeelingRun::fusionFrees(int x, const std::vector<int>& set, const ActionKey& key, int k) const {
  // The fused partition X ∪ set has the action if every member has it (§3.4.1.1), and is free at
  // k if no member is blocked there by a part outside the fusion.
  std::vector<int> inside = tree().node(x).parts;
  for (int y : set) inside.insert(inside.end(), tree().node(y).parts.begin(), tree().node(y).parts.end());
  std::sort(inside.begin(), inside.end());
  std::vector<int> parts;
  for (int y : set) {
    if (tree().node(y).extendedLegs) return false;
    const NodeActions& na = actionsOf(y);
    const auto a = std::find_if(na.actions.begin(), na.actions.end(), [&](const PartitionAction& pa) { return pa.key() == key; });
    if (a == na.actions.end()) return false;
    parts.clear();
    blockersAt(y, na, *a, k, parts);
    for (int q : parts)
      if (!std::binary_search(inside.begin(), inside.end(), q)) return false;
  }
  return true;
}

std::optional<std::vector<int>> PeelingRun::fusionClosure(int x, const ActionKey& key, int k) const {
  auto set = closureOf({x}, key, k, -1, {});
  if (set) set->erase(std::find(set->begin(), set->end(), x));
  return set;
}

std::optional<std::vector<int>> PeelingRun::closureOf(std::vector<int> seeds, const ActionKey& key, int k, int anchor,
                                                      const std::vector<char>& gone) const {
  // Breadth first from the seeds: every member's blockers at (key, k), as the siblings holding
  // them, join the set. A sibling is blocked (isActive) by the members too, which the set holds
  // anyway, so the closure is exactly "no member is blocked from outside" (fusionFrees).
  std::vector<int>& members = seeds;
  std::vector<int> parts;
  std::vector<char> in(tree().nodes().size(), 0);
  for (int y : members) in[y] = 1;
  for (std::size_t at = 0; at < members.size(); ++at) {
    const int y = members[at];
    if (y == anchor || fixedNode_[y] || tree().node(y).extendedLegs) return std::nullopt;
    const NodeActions& na = actionsOf(y);
    const auto a = std::find_if(na.actions.begin(), na.actions.end(), [&](const PartitionAction& pa) { return pa.key() == key; });
    if (a == na.actions.end()) return std::nullopt;
    parts.clear();
    blockersAt(y, na, *a, k, parts);
    for (int z : partsToPartitions(y, parts))
      if (!in[z] && (gone.empty() || !gone[z])) {
        in[z] = 1;
        members.push_back(z);
      }
  }
  std::sort(members.begin(), members.end());
  return std::move(members);
}

int PeelingRun::instanceCount(const ActionKey& key) const {
  const PreprocessParams& p = index_->info().params;
  return key.type == ActionType::Singular ? p.res * p.res : p.stops;
}

bool PeelingRun::freeableWithout(int x, const std::vector<char>& gone) const {
  const auto& designated = tree().node(x).designated;
  for (const ActionKey& key : actionKeys(x)) {
    if (designated && !(designated->key == key)) continue;
    for (int k = 0, count = instanceCount(key); k < count; ++k)
      if (closureOf({x}, key, k, -1, gone)) return true;
  }
  return false;
}

std::vector<int> PeelingRun::directBlockers(int x) const {
  std::vector<int> out;
  for (const Problem::ActionBlockers& a : activeBlockers(x)) out.insert(out.end(), a.blockers.begin(), a.blockers.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

PeelingRun::FreeingSet PeelingRun::smallestFreeingSet(int x) const {
  FreeingSet best;
  auto offer = [&](const std::vector<int>& parts, const ActionKey& key, int k) {
    std::vector<int> set = partsToPartitions(x, parts);
    for (int p : set)
      if (fixedNode_[p]) return;  // a fixed part never leaves (§3.3.1)
    if (best.key && set.size() > best.partitions.size()) return;
    if (best.key && set.size() == best.partitions.size() && (best.fusionFrees || k < 0)) return;
    // Among the smallest, one whose fusion frees X as well (then "remove or fuse" both work).
    const bool fuses = k >= 0 && !set.empty() && fusionFrees(x, set, key, k);
    if (!best.key || set.size() < best.partitions.size() || fuses) best = {std::move(set), key, fuses};
  };
  const PartitionNode& nd = tree().node(x);
  if (nd.extendedLegs) {
    std::vector<int> parts;
    for (int q : nd.extendedBlockers) {
      bool erased = true;  // as extendedFree: erased only when erased for every part of X
      for (int p : nd.parts) erased = erased && erasedRel(p, extendedKey(), q);
      if (isActive(q, x) && !erased) parts.push_back(q);
    }
    offer(parts, extendedKey(), -1);  // an extended motion is swept for X alone: no fusion claim
    return best;
  }
  const NodeActions& na = actionsOf(x);
  std::vector<int> parts;
  for (ActionType type : {ActionType::Singular, ActionType::Dual})
    for (const PartitionAction& a : na.actions) {
      if (a.key().type != type || (nd.designated && !(nd.designated->key == a.key()))) continue;
      const bool singular = type == ActionType::Singular;
      // What must go for sample k (singular: every blocker whose mask has k) or stop k (dual: the
      // primary blockers at or before k, and the secondary blockers whose ranges hold k).
      const int count = singular ? index_->res() * index_->res() : index_->stops();
      for (int k = 0; k < count; ++k) {
        if (nd.designated && ((singular && nd.designated->sample && *nd.designated->sample != k) ||
                              (!singular && nd.designated->stop && *nd.designated->stop != k)))
          continue;
        parts.clear();
        blockersAt(x, na, a, k, parts);
        offer(parts, a.key(), k);
      }
    }
  return best;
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
  const NodeActions& na = actionsOf(x);
  for (const PartitionAction& a : na.actions) {
    if (!(a.key() == key)) continue;
    PeelingRun onlyFixed = *this;
    for (int q = 0; q < index_->partCount(); ++q)
      if (!fixed_[q]) onlyFixed.removedDepth_[q] = std::numeric_limits<int>::max() / 2;
    ChosenAction c;
    const bool ok = a.key().type == ActionType::Singular ? onlyFixed.singularFree(x, na, a, &*nd.designated, c)
                                                         : onlyFixed.dualFree(x, na, a, &*nd.designated, c);
    return !ok;
  }
  return false;
}

}  // namespace dismantle
