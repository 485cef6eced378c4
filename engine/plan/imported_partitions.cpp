#include "engine/plan/imported_partitions.h"

#include <algorithm>

namespace dismantle {

void importSubassemblies(PartitionTree& tree, const std::vector<Subassembly>& subs) {
  const int n = tree.partCount();
  std::vector<int> partitionOf(subs.size(), -1);
  // Children have larger indices than their parents, so going backwards fuses them first.
  for (std::size_t s = subs.size(); s-- > 0;) {
    std::vector<int> members;
    bool fits = true;
    for (int p : subs[s].parts) {
      fits = fits && p >= 0 && p < n && tree.node(tree.leafOf(p)).parent == PartitionTree::kRoot;
      if (fits) members.push_back(tree.leafOf(p));
    }
    for (int c : subs[s].children) {
      fits = fits && c > int(s) && c < int(subs.size()) && partitionOf[std::size_t(c)] >= 0 &&
             tree.node(partitionOf[std::size_t(c)]).parent == PartitionTree::kRoot;
      if (fits) members.push_back(partitionOf[std::size_t(c)]);
    }
    std::sort(members.begin(), members.end());
    fits = fits && members.size() >= 2 && std::adjacent_find(members.begin(), members.end()) == members.end();
    if (!fits) continue;
    const int id = tree.fuse(members);
    tree.node(id).name = subs[s].name;
    partitionOf[s] = id;
  }
}

std::vector<int> importedPartitionsToDissolve(const PartitionTree& tree, const PlanResult& plan) {
  if (plan.solved) return {};
  std::vector<char> removed(tree.nodes().size(), 0);
  for (const PeelingPhase& ph : plan.peeling)
    for (const Actor& a : ph.actors) removed[std::size_t(a.partition)] = 1;
  // A partition the user marked required or gave an action is theirs now: dissolving it would
  // drop that edit.
  auto imported = [&](int x) {
    if (!tree.valid(x) || x == PartitionTree::kRoot || removed[std::size_t(x)]) return false;
    const PartitionNode& n = tree.node(x);
    return !n.name.empty() && !n.required && !n.designated && !n.extendedLegs;
  };
  // Least first: the stuck ones holding required parts; else what the diagnosis names around
  // them; else whatever imported partition peeling left in place.
  std::vector<int> stuck, named, inPlace;
  for (const Problem& pr : plan.problems) {
    if (imported(pr.partition)) (pr.reason == "stuck" ? stuck : named).push_back(pr.partition);
    for (int b : pr.blockers)
      if (imported(b)) named.push_back(b);
    for (const Problem::ActionBlockers& a : pr.perAction)
      for (int b : a.blockers)
        if (imported(b)) named.push_back(b);
  }
  for (const PartitionNode& nd : tree.nodes()) {
    if (!imported(nd.id)) continue;
    bool left = true;
    for (int x = nd.parent; x > PartitionTree::kRoot && left; x = tree.node(x).parent) left = !removed[std::size_t(x)];
    if (left) inPlace.push_back(nd.id);
  }
  std::vector<int>& out = !stuck.empty() ? stuck : !named.empty() ? named : inPlace;
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace dismantle
