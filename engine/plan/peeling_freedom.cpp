// Freedom of a partition at the current state of a peeling run (§3.4.1.1, Alg. 4.3, SPEC §4.2–4.3):
// its removal actions (those all its parts have), singular masks OR-ed over active blockers, dual
// chains up to the first inaccessible stop, extended motions, and the choice among free actions.
#include <algorithm>
#include <limits>

#include "engine/plan/peeling.h"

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

int PeelingRun::dualChain(int x, const NodeActions& na, const PartitionAction& a) const {
  const StaticInfo& info = index_->info();
  int limit = index_->stops();  // min over active primary blockers of the first blocked stop
  forMembers(x, na, a, [&](const Member& m) {
    for (const PrimaryBlocker& b : info.actions[m.part].dual[m.index].primaryBlockers)
      if (b.firstBlockedStop < limit && isActive(b.part, x) && !erasedRel(m.part, a.key(), b.part))
        limit = b.firstBlockedStop;
  });
  if (limit <= 0) return limit;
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
  return limit;
}

std::vector<StopState> PeelingRun::dualStopStates(int x, const ActionKey& key) const {
  const NodeActions& na = actionsOf(x);
  for (const PartitionAction& a : na.actions) {
    if (a.key() != key || key.type != ActionType::Dual) continue;
    std::vector<StopState> out(static_cast<std::size_t>(index_->stops()), StopState::Unreachable);
    const int limit = dualChain(x, na, a);
    for (int k = 0; k < limit; ++k)
      out[k] = ((covered_[k >> 6] >> (k & 63)) & 1) ? StopState::Blocked : StopState::Free;
    return out;
  }
  return {};
}

bool PeelingRun::dualFree(int x, const NodeActions& na, const PartitionAction& a, const Designation* des,
                          ChosenAction& chosen) const {
  const int limit = dualChain(x, na, a);
  if (limit <= 0) return false;
  const std::vector<std::uint64_t>& covered = covered_;
  const StaticInfo& info = index_->info();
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

}  // namespace dismantle
