#include "engine/plan/hierarchy.h"

#include <algorithm>
#include <cstdint>
#include <tuple>
#include <unordered_map>

namespace dismantle {

void buildHierarchy(const HierarchyInput& in, PlanResult& out) {
  out.layers.clear();
  out.phases.clear();
  out.sequence.clear();
  // Where each actor was removed.
  // Per partition id: (peeling phase, actor) where it was removed, (−1, null) if never.
  std::vector<std::pair<int, const Actor*>> removedAt(in.tree->nodes().size(), {-1, nullptr});
  for (std::size_t t = 0; t < in.peeling->size(); ++t)
    for (const Actor& a : (*in.peeling)[t].actors) removedAt[a.partition] = {static_cast<int>(t), &a};
  std::unordered_map<int, std::vector<int>> computed;
  auto blockersOf = [&](int x) -> const std::vector<int>& {
    static const std::vector<int> none;
    if (in.blockersOf) {
      auto it = computed.find(x);
      if (it == computed.end()) it = computed.emplace(x, in.blockersOf(x)).first;
      return it->second;
    }
    auto it = in.blockers->find(x);
    return it == in.blockers->end() ? none : it->second;
  };

  // Nodes: the closure of the required partitions under "is blocked by" (recBuild of Alg. 4.4).
  std::vector<int> nodes;
  std::unordered_map<int, int> slot;
  std::vector<int> stack;
  auto removed = [&](int x) { return x >= 0 && x < static_cast<int>(removedAt.size()) && removedAt[x].second; };
  for (int r : in.required)
    if (removed(r) && !slot.count(r)) {
      slot[r] = -1;
      stack.push_back(r);
    }
  while (!stack.empty()) {
    const int x = stack.back();
    stack.pop_back();
    nodes.push_back(x);
    for (int b : blockersOf(x))
      if (removed(b) && !slot.count(b)) {
        slot[b] = -1;
        stack.push_back(b);
      }
  }
  // Removal order (peeling phase, then id): blockers always come from strictly earlier phases.
  std::sort(nodes.begin(), nodes.end(), [&](int a, int b) {
    return std::make_pair(removedAt[a].first, a) < std::make_pair(removedAt[b].first, b);
  });
  for (std::size_t k = 0; k < nodes.size(); ++k) slot[nodes[k]] = static_cast<int>(k);

  // Alg. 4.4, first loop: req_set = blockers ∪ the req_sets of the blockers; dep_set = the blockers
  // that are not already indirect ones. (The printed algorithm subtracts req_set itself, which
  // always contains the blockers and would leave dep_set empty; §3.4.2.2 defines dependencies as
  // "direct blockers minus all indirect blockers", which is what is computed here.)
  const std::size_t words = (nodes.size() + 63) / 64;
  std::vector<std::vector<std::uint64_t>> req(nodes.size(), std::vector<std::uint64_t>(words, 0));
  std::vector<std::vector<int>> deps(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    std::vector<std::uint64_t> indirect(words, 0);
    std::vector<int> direct;
    for (int b : blockersOf(nodes[k])) {
      auto it = slot.find(b);
      if (it == slot.end() || it->second < 0) continue;
      const int s = it->second;
      direct.push_back(s);
      for (std::size_t w = 0; w < words; ++w) indirect[w] |= req[s][w];
    }
    req[k] = indirect;
    for (int s : direct) {
      req[k][s >> 6] |= std::uint64_t{1} << (s & 63);
      if (!((indirect[s >> 6] >> (s & 63)) & 1)) deps[k].push_back(nodes[s]);
    }
    std::sort(deps[k].begin(), deps[k].end());
  }

  // Layers: latest removal first, each node one layer above its highest dependent (longest path
  // to a node nothing depends on; the transitive reduction keeps the longest paths).
  std::vector<int> layer(nodes.size(), 0);
  for (std::size_t k = nodes.size(); k-- > 0;)
    for (int d : deps[k]) layer[slot[d]] = std::max(layer[slot[d]], layer[k] + 1);
  const int top = nodes.empty() ? -1 : *std::max_element(layer.begin(), layer.end());
  out.layers.assign(top + 1, {});
  for (std::size_t k = 0; k < nodes.size(); ++k) out.layers[layer[k]].push_back(nodes[k]);
  for (auto& l : out.layers) std::sort(l.begin(), l.end());

  // Animation phases: layers from the top down; within a phase, similar partitions adjacent,
  // classes ordered by their smallest id.
  auto similarity = [&](int x) {
    std::vector<int> groups;
    for (int q : in.tree->node(x).parts) groups.push_back((*in.groupOfPart)[q]);
    std::sort(groups.begin(), groups.end());
    return std::make_pair(groups, removedAt[x].second->action.key);
  };
  for (int l = top; l >= 0; --l) {
    std::vector<int> phase = out.layers[l];
    std::map<std::pair<std::vector<int>, ActionKey>, int> classMin;
    for (int x : phase) {
      auto key = similarity(x);
      auto it = classMin.find(key);
      if (it == classMin.end() || x < it->second) classMin[key] = x;
    }
    std::stable_sort(phase.begin(), phase.end(), [&](int a, int b) {
      return std::make_pair(classMin[similarity(a)], a) < std::make_pair(classMin[similarity(b)], b);
    });
    const int phaseIndex = static_cast<int>(out.phases.size());
    for (int x : phase) {
      SequenceStep s;
      s.partition = x;
      s.phase = phaseIndex;
      s.layer = l;
      s.action = removedAt[x].second->action;
      s.dependencies = deps[slot[x]];
      out.sequence.push_back(std::move(s));
    }
    out.phases.push_back(std::move(phase));
  }
}

}  // namespace dismantle
