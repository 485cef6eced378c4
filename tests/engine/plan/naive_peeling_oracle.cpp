#include "naive_peeling_oracle.h"

#include <algorithm>
#include <set>

#include "engine/plan/peeling.h"

namespace dismantle::test {
namespace {

struct Ctx {
  const BlockingIndex& index;
  const ProblemState& state;
  std::set<int> removed;

  const PartitionTree& tree() const { return state.tree; }
  bool fixedPart(int q) const {
    return index.info().fixed[q] || state.plannerFixed[q];
  }
  bool erased(int p, const ActionKey& k, int q) const {
    return std::find(state.erased.begin(), state.erased.end(), ErasedRelation{p, k, q}) != state.erased.end();
  }
  // q blocks x iff q is in x's parent, not in x, and its sibling partition is still there.
  bool present(int q, int x) const {
    const PartitionNode& nx = tree().node(x);
    if (std::count(nx.parts.begin(), nx.parts.end(), q)) return false;
    const auto& pp = tree().node(nx.parent).parts;
    if (!std::count(pp.begin(), pp.end(), q)) return false;
    int s = tree().leafOf(q);
    while (tree().node(s).parent != nx.parent) s = tree().node(s).parent;
    return !removed.count(s);
  }
  Aabb box(int x) const {
    Aabb b;
    for (int q : tree().node(x).parts) b.extend(index.partBox(q));
    return b;
  }

  std::optional<ChosenAction> singular(int x, const ActionKey& key, const Designation* des) const {
    const StaticInfo& info = index.info();
    SampleMask blocked = 0;
    const SingularAction* first = nullptr;
    for (int p : tree().node(x).parts) {
      const SingularAction& sa = info.actions[p].singular[*index.find(p, key)];
      if (!first) first = &sa;
      for (const auto& b : sa.blockers)
        if (present(b.part, x) && !erased(p, key, b.part)) blocked |= b.mask;
    }
    const int res = info.params.res;
    std::vector<int> clear;
    for (int k = 0; k < res * res; ++k)
      if (!((blocked >> k) & 1)) clear.push_back(k);
    if (clear.empty()) return std::nullopt;
    int sample;
    if (des && des->sample) {
      if (!std::count(clear.begin(), clear.end(), *des->sample)) return std::nullopt;
      sample = *des->sample;
    } else {
      // nearest the centre, lowest index on ties
      const int c = centreSample(res);
      sample = clear[0];
      auto d2 = [&](int k) { return (k % res - c % res) * (k % res - c % res) + (k / res - c / res) * (k / res - c / res); };
      for (int k : clear)
        if (d2(k) < d2(sample)) sample = k;
    }
    ChosenAction a;
    a.type = ActionType::Singular;
    a.key = key;
    a.dir = first->dir;
    a.sample = sample;
    a.sampleDir = index.sampleDir(first->dir, sample);
    a.exitDistance = exitDistance(box(x), index.assembly().bbox, a.sampleDir);
    return a;
  }

  std::optional<ChosenAction> dual(int x, const ActionKey& key, const Designation* des) const {
    const StaticInfo& info = index.info();
    const int n = info.params.stops;
    int limit = n;
    std::vector<bool> cov(n, false);
    const DualAction* first = nullptr;
    for (int p : tree().node(x).parts) {
      const DualAction& da = info.actions[p].dual[*index.find(p, key)];
      if (!first) first = &da;
      for (const auto& b : da.primaryBlockers)
        if (present(b.part, x) && !erased(p, key, b.part)) limit = std::min(limit, b.firstBlockedStop);
      for (const auto& b : da.secondaryBlockers)
        if (present(b.part, x) && !erased(p, key, b.part))
          for (const auto& r : b.stops)
            for (int k = r.first; k <= r.last; ++k) cov[k] = true;
    }
    int stop = -1;
    for (int k = 0; k < limit; ++k)
      if (!cov[k] && (!des || !des->stop || *des->stop == k)) {
        stop = k;
        break;
      }
    if (stop < 0) return std::nullopt;
    ChosenAction a;
    a.type = ActionType::Dual;
    a.key = key;
    a.primary = first->primary;
    a.secondary = first->secondary;
    a.stop = stop;
    a.exitDistance = stop * info.delta +
                     exitDistance(box(x).translated(first->primary * (stop * info.delta)), index.assembly().bbox, first->secondary);
    return a;
  }

  std::optional<ChosenAction> evaluate(int x) const {
    const PartitionNode& nd = tree().node(x);
    for (int q : nd.parts)
      if (fixedPart(q)) return std::nullopt;
    if (nd.extendedLegs) {
      for (int q : nd.extendedBlockers) {
        if (!present(q, x)) continue;
        bool all = true;
        for (int p : nd.parts) all = all && erased(p, extendedKey(), q);
        if (!all) return std::nullopt;
      }
      ChosenAction a;
      a.type = ActionType::Extended;
      a.key = extendedKey();
      a.legs = *nd.extendedLegs;
      Aabb b = box(x);
      double travelled = 0;
      for (std::size_t k = 0; k + 1 < a.legs.size(); ++k) {
        b = b.translated(a.legs[k]);
        travelled += a.legs[k].norm();
      }
      a.exitDistance = travelled + exitDistance(b, index.assembly().bbox, a.legs.back().normalized());
      return a;
    }
    // Actions every part has, in the first part's order.
    std::vector<ActionKey> keys;
    for (const PartActionRef& r : index.actionsOf(nd.parts[0])) {
      bool all = true;
      for (int p : nd.parts) all = all && index.find(p, r.key).has_value();
      if (all) keys.push_back(r.key);
    }
    if (nd.designated) {
      if (!std::count(keys.begin(), keys.end(), nd.designated->key)) return std::nullopt;
      return nd.designated->key.type == ActionType::Singular ? singular(x, nd.designated->key, &*nd.designated)
                                                             : dual(x, nd.designated->key, &*nd.designated);
    }
    std::optional<ChosenAction> best;
    for (const ActionKey& k : keys)
      if (k.type == ActionType::Singular)
        if (auto a = singular(x, k, nullptr); a && (!best || a->exitDistance < best->exitDistance)) best = a;
    if (best) return best;
    for (const ActionKey& k : keys)
      if (k.type == ActionType::Dual)
        if (auto a = dual(x, k, nullptr); a && (!best || a->exitDistance < best->exitDistance)) best = a;
    return best;
  }
};

bool containsRequired(const PartitionTree& t, int x) {
  if (t.node(x).required) return true;
  for (int c : t.node(x).children)
    if (containsRequired(t, c)) return true;
  return false;
}

}  // namespace

std::vector<PeelingPhase> naivePeel(const BlockingIndex& index, const ProblemState& state, bool& solved) {
  Ctx ctx{index, state, {}};
  const PartitionTree& t = state.tree;
  std::set<int> required;
  for (const PartitionNode& n : t.nodes())
    if (n.alive && n.required && n.id != 0) required.insert(n.id);
  std::set<int> observed(t.node(0).children.begin(), t.node(0).children.end());
  std::vector<PeelingPhase> phases;
  while (!required.empty()) {
    PeelingPhase ph;
    for (int x : observed)
      if (auto a = ctx.evaluate(x)) ph.actors.push_back({x, *a});
    if (ph.actors.empty()) break;
    for (const Actor& a : ph.actors) {
      ctx.removed.insert(a.partition);
      observed.erase(a.partition);
      required.erase(a.partition);
      for (int c : t.node(a.partition).children)
        if (containsRequired(t, c)) observed.insert(c);
    }
    phases.push_back(ph);
  }
  solved = required.empty();
  return phases;
}

}  // namespace dismantle::test
