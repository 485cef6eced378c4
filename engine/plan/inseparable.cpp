#include "engine/plan/inseparable.h"

#include <algorithm>
#include <map>
#include <set>

namespace dismantle {
namespace {

bool hasOwnMotion(const PartitionNode& n) { return n.designated.has_value() || n.extendedLegs.has_value(); }

}  // namespace

std::vector<InseparableSet> findInseparable(const PeelingRun& run) {
  const PartitionTree& tree = run.tree();
  std::map<int, InseparableSet> byTarget;
  for (int x : run.observedList()) {
    const PartitionNode& nd = tree.node(x);
    if (run.removed(x) || !run.containsRequired(x) || nd.parent == PartitionTree::kRoot) continue;
    if (!run.removed(nd.parent) || hasOwnMotion(nd)) continue;
    InseparableSet& s = byTarget[nd.parent];
    s.target = nd.parent;
    s.stuck.push_back(x);
    for (int d : tree.subtree(x))
      if (tree.node(d).required) s.required.push_back(d);
  }
  std::vector<InseparableSet> out;
  for (auto& [target, s] : byTarget) {
    std::sort(s.stuck.begin(), s.stuck.end());
    std::sort(s.required.begin(), s.required.end());
    // What stays in the target when it leaves: its parts less those of partitions the run took
    // out of it (children holding other required ones that could leave it).
    std::set<int> gone;
    for (int d : tree.subtree(target))
      if (d != target && run.removed(d)) gone.insert(tree.node(d).parts.begin(), tree.node(d).parts.end());
    for (int q : tree.node(target).parts)
      if (!gone.count(q)) s.together.push_back(q);
    out.push_back(std::move(s));
  }
  return out;
}

bool coversRemainingRequired(const PeelingRun& run, const std::vector<InseparableSet>& sets) {
  std::size_t covered = 0;
  for (const InseparableSet& s : sets) covered += s.required.size();
  return static_cast<int>(covered) == run.requiredLeft();
}

}  // namespace dismantle
