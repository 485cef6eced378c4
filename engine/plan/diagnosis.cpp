#include "engine/plan/diagnosis.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

namespace dismantle {
namespace {

std::vector<int> unionOf(const std::vector<Problem::ActionBlockers>& per) {
  std::set<int> s;
  for (const auto& a : per) s.insert(a.blockers.begin(), a.blockers.end());
  return {s.begin(), s.end()};
}

// The partitions of `blockers` that hold a fixed part.
std::vector<int> holdingFixed(const PeelingRun& run, const std::vector<int>& blockers) {
  std::vector<int> out;
  for (int b : blockers) {
    bool anyFixed = false;
    for (int q : run.tree().node(b).parts) anyFixed = anyFixed || run.partFixed(q);
    if (anyFixed) out.push_back(b);
  }
  return out;
}

bool hasDesignation(const PartitionNode& n) { return n.designated.has_value() || n.extendedLegs.has_value(); }

// The blocker named by most actions (lowest id on ties), and the fewest partitions to remove.
void explain(const PeelingRun& run, Problem& p) {
  std::map<int, int> count;
  for (const auto& a : p.perAction)
    for (int b : a.blockers) ++count[b];
  for (const auto& [b, c] : count)
    if (c > p.mostBlockingCount) p.mostBlocking = b, p.mostBlockingCount = c;
  PeelingRun::FreeingSet f = run.smallestFreeingSet(p.partition);
  p.freedByRemoving = std::move(f.partitions);
  p.freedAction = f.key;
  p.freedByFusing = f.fusionFrees;
  p.fixedBlockers = holdingFixed(run, unionOf(p.perAction));
}

}  // namespace

std::vector<Problem> diagnose(const PeelingRun& run, const std::vector<int>& settled) {
  const PartitionTree& tree = run.tree();
  std::vector<Problem> problems;
  std::set<std::pair<int, std::string>> reported;
  auto report = [&](Problem p) {
    if (!reported.insert({p.partition, p.reason}).second) return;
    if (p.reason == "stuck" || p.reason == "problem") explain(run, p);
    problems.push_back(std::move(p));
  };

  // Stuck partitions: observed, not removed, holding a required partition.
  std::vector<int> stuck;
  for (int x : run.observedList())
    if (!run.removed(x) && run.containsRequired(x) && std::find(settled.begin(), settled.end(), x) == settled.end())
      stuck.push_back(x);
  std::sort(stuck.begin(), stuck.end());

  // Designated-action graph: x -> partitions blocking x's designated action right now.
  std::map<int, std::vector<int>> designatedEdges;
  std::set<int> visited;
  std::vector<int> queue = stuck;
  while (!queue.empty()) {
    const int x = queue.back();
    queue.pop_back();
    if (!visited.insert(x).second) continue;
    const PartitionNode& nd = tree.node(x);
    const auto per = run.activeBlockers(x);
    const std::vector<int> blockers = unionOf(per);
    const bool isStuckRequired = std::binary_search(stuck.begin(), stuck.end(), x);
    if (isStuckRequired) {
      Problem p{x, run.hasAnyAction(x) ? "stuck" : "no_actions", blockers, per};
      report(p);
    }
    if (hasDesignation(nd)) {
      if (run.blockedByFixedAlone(x)) report({x, "futile", holdingFixed(run, blockers), per});
      designatedEdges[x] = blockers;
      for (int b : blockers)
        if (!run.removed(b)) queue.push_back(b);
    } else if (!isStuckRequired) {
      report({x, run.hasAnyAction(x) ? "problem" : "no_actions", blockers, per});
    } else {
      // Name the partitions that hold a stuck required one in place (e.g. a stuck pair, Fig. 3.5);
      // a blocker with a designated action is followed instead (its blockers, futile or circular),
      // since problem partitions are the irremovable ones without one (§3.4.3).
      for (int b : blockers) {
        if (run.removed(b) || visited.count(b)) continue;
        if (hasDesignation(tree.node(b))) {
          queue.push_back(b);
          continue;
        }
        visited.insert(b);
        const auto bper = run.activeBlockers(b);
        bool fixedOnly = !run.hasAnyAction(b);
        if (!fixedOnly) report({b, "problem", unionOf(bper), bper});
      }
    }
  }

  // Circular dependencies among designated actions: strongly connected components of size ≥ 2.
  std::map<int, int> index, low;
  std::vector<int> st;
  std::set<int> onStack;
  int counter = 0;
  std::function<void(int)> strong = [&](int v) {
    index[v] = low[v] = counter++;
    st.push_back(v);
    onStack.insert(v);
    for (int w : designatedEdges[v]) {
      if (!designatedEdges.count(w)) continue;
      if (!index.count(w)) {
        strong(w);
        low[v] = std::min(low[v], low[w]);
      } else if (onStack.count(w)) {
        low[v] = std::min(low[v], index[w]);
      }
    }
    if (low[v] == index[v]) {
      std::vector<int> comp;
      int w;
      do {
        w = st.back();
        st.pop_back();
        onStack.erase(w);
        comp.push_back(w);
      } while (w != v);
      if (comp.size() >= 2) {
        std::sort(comp.begin(), comp.end());
        for (int c : comp) {
          std::vector<int> others;
          for (int o : comp)
            if (o != c) others.push_back(o);
          report({c, "circular", others, {}});
        }
      }
    }
  };
  std::vector<int> keys;
  for (auto& [k, v] : designatedEdges) keys.push_back(k);
  for (int k : keys)
    if (!index.count(k)) strong(k);
  // The stuck partitions lead (what the user asked for), the partitions behind them follow.
  std::stable_sort(problems.begin(), problems.end(), [](const Problem& a, const Problem& b) {
    return (a.reason == "stuck") > (b.reason == "stuck");
  });
  return problems;
}

}  // namespace dismantle
