// Unities (§4.1.5.4, SPEC §3.9): pairs (A, B) that no evaluated action of A frees from B and no
// action of B frees from A, each pair on its own (all other parts ignored).
//   S(d) frees A from B iff B's mask for A on d is not full (some sample clear of B).
//   D(p,s) frees A from B iff some stop k < f_B (any k < n when B is no primary blocker) is not in
//   B's secondary set.
// A fixed part has no actions, so nothing of its own frees it: a movable part stuck on a fixed part
// forms a unity with it. Pairs of two fixed parts are not reported (neither ever moves).
#include <algorithm>
#include <map>

#include "engine/preprocess/stages.h"

namespace dismantle {
namespace {

// Parts B from which no action of part a frees a (ascending).
std::vector<int> stuckOn(const StaticInfo& info, int a) {
  const PartActions& acts = info.actions[a];
  if (acts.singular.empty() && acts.dual.empty()) return {};
  const int n = info.params.stops;
  const SampleMask full = fullMask(info.params.res);
  // count[B] = number of actions of a that B does not let a escape
  std::map<int, int> count;
  for (const SingularAction& s : acts.singular)
    for (const SingularBlocker& b : s.blockers)
      if (b.mask == full) ++count[b.part];
  for (const DualAction& d : acts.dual) {
    std::map<int, int> firstBlocked;  // f_B
    for (const PrimaryBlocker& pb : d.primaryBlockers) firstBlocked[pb.part] = pb.firstBlockedStop;
    for (const SecondaryBlocker& sb : d.secondaryBlockers) {
      const auto it = firstBlocked.find(sb.part);
      const int limit = it == firstBlocked.end() ? n : std::min(n, it->second);  // stops 0..limit-1 reachable
      // not freed iff every stop 0..limit-1 is in the secondary set
      int covered = 0;  // stops 0..covered-1 are blocked
      for (const StopRange& r : sb.stops) {
        if (r.first > covered) break;
        covered = std::max(covered, r.last + 1);
      }
      if (covered >= limit) ++count[sb.part];
    }
    // A primary blocker with f_B = ... cannot be "not freeing" unless its secondary set covers the
    // reachable stops (stop 0 is always reachable since f_B >= 1), handled above.
  }
  const int total = static_cast<int>(acts.singular.size() + acts.dual.size());
  std::vector<int> out;
  for (const auto& [b, c] : count)
    if (c == total) out.push_back(b);
  return out;
}

}  // namespace

std::vector<std::pair<int, int>> findUnities(const StaticInfo& info) {
  const int np = static_cast<int>(info.actions.size());
  std::vector<std::vector<int>> stuck(np);
  for (int a = 0; a < np; ++a) stuck[a] = stuckOn(info, a);
  auto isStuck = [&](int a, int b) {
    if (info.fixed[a]) return true;  // no action of a fixed part frees it
    return std::binary_search(stuck[a].begin(), stuck[a].end(), b);
  };
  std::vector<std::pair<int, int>> out;
  for (int a = 0; a < np; ++a)
    for (int b : stuck[a]) {
      const int i = std::min(a, b), j = std::max(a, b);
      if (info.fixed[i] && info.fixed[j]) continue;
      if (isStuck(b, a)) out.push_back({i, j});
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace dismantle
