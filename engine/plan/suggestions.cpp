#include "engine/plan/suggestions.h"

#include <algorithm>
#include <numeric>
#include <set>

namespace dismantle {
namespace {

// Whether the parts of these partitions form one piece in the contact graph (union-find over
// the contacts between them).
bool contactConnected(const PartitionTree& tree, const std::vector<int>& partitions, const StaticInfo& info) {
  std::vector<int> parts = tree.partsOf(partitions);
  std::sort(parts.begin(), parts.end());
  if (parts.size() < 2) return true;
  std::vector<int> root(parts.size());
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  auto slot = [&](int q) {
    const auto it = std::lower_bound(parts.begin(), parts.end(), q);
    return it != parts.end() && *it == q ? static_cast<int>(it - parts.begin()) : -1;
  };
  std::size_t pieces = parts.size();
  for (const auto& [i, j] : info.contacts) {
    const int a = slot(i), b = slot(j);
    if (a < 0 || b < 0) continue;
    const int ra = find(a), rb = find(b);
    if (ra != rb) {
      root[ra] = rb;
      --pieces;
    }
  }
  return pieces == 1;
}

// The fallback when no set holding X can leave (every closure of X reaches a fixed part): sets
// of X's siblings that leave as one along some action with X in place and after which X, alone or
// fused, can leave too — Li et al. 2008's "largest detachable" subassembly, restricted to what
// holds X. For every action of a sibling blocking X and every sample / stop, each such blocker's
// closure with X as an anchor is a detachable set, and so is their union (a union of closed sets
// is closed); the ones whose removal frees X are offered. Chains of two detachments before X is
// free are not searched (a fusion round at a time makes them, when each step frees the next).
std::vector<FusionSuggestion> detachments(const PeelingRun& run, int x, const StaticInfo& info, const Sections& sections) {
  const PartitionTree& tree = run.tree();
  const std::vector<int> blockers = run.directBlockers(x);
  std::set<ActionKey> keys;
  for (int y : blockers)
    for (const ActionKey& key : run.actionKeys(y)) keys.insert(key);
  std::vector<FusionSuggestion> out;
  std::set<std::vector<int>> seen;
  std::vector<char> gone(tree.nodes().size(), 0);
  auto offer = [&](const std::vector<int>& set, const ActionKey& key, int k) {
    if (set.empty() || !seen.insert(set).second) return;
    if (crossingPair(sections, tree.partsOf(set)).first >= 0) return;
    for (int y : set) gone[y] = 1;
    const bool frees = run.freeableWithout(x, gone);
    for (int y : set) gone[y] = 0;
    if (!frees) return;
    out.push_back(FusionSuggestion{x, set, key, k, contactConnected(tree, set, info), {x}, true});
  };
  for (const ActionKey& key : keys) {
    for (int k = 0, count = run.instanceCount(key); k < count; ++k) {
      std::set<int> all;
      for (int y : blockers)
        if (const auto set = run.closureOf({y}, key, k, x, {})) {
          offer(*set, key, k);
          all.insert(set->begin(), set->end());
        }
      offer(std::vector<int>(all.begin(), all.end()), key, k);
    }
  }
  return out;
}

}  // namespace

std::vector<FusionSuggestion> suggestFusions(const PeelingRun& run, const std::vector<Problem>& problems,
                                             const StaticInfo& info, const Sections& sections,
                                             std::size_t perStuck) {
  const PartitionTree& tree = run.tree();
  std::vector<int> stuck;
  for (const Problem& p : problems)
    if (p.reason == "stuck") stuck.push_back(p.partition);
  std::sort(stuck.begin(), stuck.end());
  std::vector<FusionSuggestion> out;
  for (int x : stuck) {
    // Every action (singular first, the designated one only if set) and sample / stop.
    const auto& designated = tree.node(x).designated;
    std::vector<FusionSuggestion> mine;
    std::set<std::vector<int>> seen;
    for (ActionType type : {ActionType::Singular, ActionType::Dual})
      for (const ActionKey& key : run.actionKeys(x)) {
        if (key.type != type || (designated && !(designated->key == key))) continue;
        for (int k = 0, count = run.instanceCount(key); k < count; ++k) {
          const auto set = run.fusionClosure(x, key, k);
          if (!set || set->empty() || !seen.insert(*set).second) continue;
          FusionSuggestion s{x, *set, key, k, true, {}};
          std::vector<int> all = *set;
          all.push_back(x);
          if (crossingPair(sections, tree.partsOf(all)).first >= 0) continue;
          s.connected = contactConnected(tree, all, info);
          for (int y : all)
            if (std::binary_search(stuck.begin(), stuck.end(), y) || tree.node(y).required) s.frees.push_back(y);
          std::sort(s.frees.begin(), s.frees.end());
          mine.push_back(std::move(s));
        }
      }
    if (mine.empty()) mine = detachments(run, x, info, sections);
    // Connected first, then fewest partitions, then the most required ones freed; stable, so
    // ties keep the action order (singular first, then k).
    std::stable_sort(mine.begin(), mine.end(), [](const FusionSuggestion& a, const FusionSuggestion& b) {
      if (a.connected != b.connected) return a.connected;
      if (a.partitions.size() != b.partitions.size()) return a.partitions.size() < b.partitions.size();
      return a.frees.size() > b.frees.size();
    });
    if (mine.size() > perStuck) mine.resize(perStuck);
    out.insert(out.end(), mine.begin(), mine.end());
  }
  return out;
}

std::vector<int> fuseSuggestions(Planner& planner, int maxRounds) {
  std::vector<int> fused;
  for (int round = 0; round < maxRounds; ++round) {
    const PlanResult plan = planner.plan();
    if (plan.solved || plan.suggestions.empty()) break;
    // One suggestion per stuck partition, disjoint within the round (a fusion changes the
    // partitions the others name).
    std::vector<char> taken(planner.tree().nodes().size(), 0);
    std::set<int> served;
    for (const FusionSuggestion& s : plan.suggestions) {
      if (served.count(s.stuck)) continue;
      const std::vector<int> ids = s.fused();
      if (std::any_of(ids.begin(), ids.end(), [&](int y) { return taken[y] != 0; })) continue;
      for (int y : ids) taken[y] = 1;
      served.insert(s.stuck);
      fused.push_back(planner.fuse(ids));
    }
    if (served.empty()) break;
  }
  return fused;
}

}  // namespace dismantle
