#include "engine/plan/plan_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/plan/action_syntax.h"

namespace dismantle {
namespace {

std::vector<std::string> namesOf(const PartitionTree& tree, const Assembly& as, const std::vector<int>& partitions) {
  std::vector<std::string> out;
  for (int x : partitions) out.push_back(partitionName(tree, as, x));
  return out;
}

// A direction in words: its axis ("+z") or components ("(0.71, 0.00, 0.71)"), and whether that is
// straight up (+1) or down (−1) along the view's up axis (0 otherwise).
struct DirectionWords {
  std::string name;
  int vertical = 0;
  // "up (+z)", "down (-y)", "along +x"
  std::string phrase() const {
    return vertical > 0 ? "up (" + name + ")" : vertical < 0 ? "down (" + name + ")" : "along " + name;
  }
};

DirectionWords directionWords(const Vec3& v, int upAxis) {
  const Vec3 d = v.normalized();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 0.99985) continue;  // cos 1°
    const int sign = d[a] > 0 ? 1 : -1;
    return {std::string(sign > 0 ? "+" : "-") + char('x' + a), a == upAxis ? sign : 0};
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f)", d.x(), d.y(), d.z());
  return {buf, 0};
}

std::string lengthText(double length) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3g", length);
  return buf;
}

std::string actionsPhrase(std::size_t n) {
  if (n == 1) return "its only action";
  return n == 2 ? "both its actions" : "all " + std::to_string(n) + " of its actions";
}

}  // namespace

std::string partitionName(const PartitionTree& tree, const Assembly& as, int partition, std::size_t max) {
  if (partition == PartitionTree::kRoot) return "the whole assembly";
  if (!tree.node(partition).name.empty()) return tree.node(partition).name;
  const std::vector<int>& parts = tree.node(partition).parts;
  if (parts.size() == 1) return as.parts[parts[0]].name;
  std::string s = "{";
  for (std::size_t k = 0; k < parts.size() && k < max; ++k) s += (k ? ", " : "") + as.parts[parts[k]].name;
  if (parts.size() > max) s += " +" + std::to_string(parts.size() - max);
  return s + "}";
}

std::string listText(const std::vector<std::string>& items) {
  std::string s;
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (k) s += k + 1 == items.size() ? " and " : ", ";
    s += items[k];
  }
  return s;
}

std::string dissolvedSentence(const DissolvedPartition& d) {
  return d.name + " cannot come off as one: planned with its parts separately";
}

std::string motionSentence(const std::string& subject, const std::vector<Vec3>& legs, int upAxis) {
  std::vector<Vec3> moves;
  for (const Vec3& l : legs)
    if (l.norm() > 0) moves.push_back(l);
  if (moves.empty()) return "Take " + subject + " out";
  std::string s;
  for (std::size_t k = 0; k + 1 < moves.size(); ++k) {
    const DirectionWords dir = directionWords(moves[k], upAxis);
    s += k == 0 ? (dir.vertical > 0 ? "Lift " : "Move ") + subject + " " + dir.phrase() : ", then " + dir.phrase();
    s += " by " + lengthText(moves[k].norm()) + " model units";
  }
  const DirectionWords last = directionWords(moves.back(), upAxis);
  if (moves.size() == 1) {
    if (last.vertical > 0) return "Lift " + subject + " out upwards (" + last.name + ")";
    if (last.vertical < 0) return "Lower " + subject + " out downwards (" + last.name + ")";
    return "Take " + subject + " out " + last.phrase();
  }
  return s + ", then take it out " + last.phrase();
}

std::string inseparableSentence(const InseparableSet& set, const PartitionTree& tree, const Assembly& as) {
  std::vector<int> requiredParts;
  for (int r : set.required)
    requiredParts.insert(requiredParts.end(), tree.node(r).parts.begin(), tree.node(r).parts.end());
  std::sort(requiredParts.begin(), requiredParts.end());
  std::vector<std::string> who, with;
  for (int q : set.together)
    (std::binary_search(requiredParts.begin(), requiredParts.end(), q) ? who : with).push_back(as.parts[q].name);
  const std::string subject = listText(who);
  if (with.empty())  // every part left in the target is required: it is the set itself
    return subject + " come out together as one (they cannot be separated by the evaluated motions)";
  return subject + (who.size() == 1 ? " comes" : " come") + " out together with " + listText(with) +
         " (they cannot be separated by the evaluated motions)";
}

std::string problemSentence(const Problem& p, const PartitionTree& tree, const Assembly& as) {
  const std::string name = partitionName(tree, as, p.partition);
  const std::vector<std::string> blockers = namesOf(tree, as, p.blockers);
  if (p.reason == "no_actions")
    return name + " has no evaluated removal action (it holds a fixed part, or its parts share no action)";
  if (p.reason == "futile")
    return name + "'s designated action is blocked by the fixed " + listText(blockers) + ", so it never becomes free";
  if (p.reason == "circular")
    return name + "'s designated action waits for " + listText(blockers) + ", whose designated actions wait for it";
  std::string s = name + (p.reason == "stuck" ? " is stuck" : " cannot be removed either");
  if (p.mostBlocking >= 0) {
    const std::size_t n = p.perAction.size();
    const std::string most = partitionName(tree, as, p.mostBlocking);
    s += ": " + most + " blocks " +
         (std::size_t(p.mostBlockingCount) == n
              ? actionsPhrase(n)
              : std::to_string(p.mostBlockingCount) + " of its " + std::to_string(n) + " actions");
  }
  if (p.freedAction) {
    const std::vector<std::string> set = namesOf(tree, as, p.freedByRemoving);
    const char* fusing = set.size() == 1 ? " (or fusing the two)" : " (or fusing it with them)";
    s += "; removing " + listText(set) + (p.freedByFusing ? fusing : "") + " would free it along " +
         actionKeyText(*p.freedAction);
  } else {
    const std::vector<std::string> fixed = namesOf(tree, as, p.fixedBlockers);
    s += "; only fixed parts hold it in every action";
    if (!fixed.empty()) s += " (" + listText(fixed) + (fixed.size() == 1 ? " is" : " are") + " fixed)";
    s += ": unfix what should move, erase a wrong blocking relation, or give it an extended motion";
  }
  return s;
}

std::string suggestionSentence(const FusionSuggestion& sg, const PartitionTree& tree, const Assembly& as) {
  const std::string where = (sg.key.type == ActionType::Singular ? " (sample " : " (stop ") + std::to_string(sg.k) + ")";
  std::string s;
  if (sg.detach) {
    s = "fuse " + listText(namesOf(tree, as, sg.partitions)) + ": together they leave along " + actionKeyText(sg.key) +
        where + ", after which " + partitionName(tree, as, sg.stuck) + " can come out";
  } else {
    s = "fuse " + partitionName(tree, as, sg.stuck) + " with " + listText(namesOf(tree, as, sg.partitions)) +
        ": together they leave along " + actionKeyText(sg.key) + where;
    if (!sg.frees.empty()) s += ", taking " + listText(namesOf(tree, as, sg.frees)) + " out";
  }
  if (!sg.connected) s += " (they do not all touch: more than one piece moved at once)";
  return s;
}

std::vector<BlockerGroup> groupByBlockers(const Problem& p) {
  std::vector<BlockerGroup> out;
  for (const Problem::ActionBlockers& a : p.perAction) {
    auto it = std::find_if(out.begin(), out.end(), [&](const BlockerGroup& g) { return g.blockers == a.blockers; });
    if (it == out.end()) it = out.insert(out.end(), BlockerGroup{a.blockers, {}});
    it->actions.push_back(a.key);
  }
  return out;
}

std::string blockerGroupText(const BlockerGroup& g, const PartitionTree& tree, const Assembly& as) {
  std::string s = g.blockers.empty() ? "free" : listText(namesOf(tree, as, g.blockers));
  s += g.actions.size() == 1 ? ":" : " (" + std::to_string(g.actions.size()) + " actions):";
  for (const ActionKey& k : g.actions) s += " " + actionKeyText(k);
  return s;
}

}  // namespace dismantle
