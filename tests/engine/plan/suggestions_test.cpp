// Subassembly suggestions when a plan is stuck (issue 12, suggestions.h): on the Fig. 3.5 sample
// the interlocked combs are proposed and, fused, leave; on random problems every suggestion is
// checked against the raw blocking relations by brute force: the fused set is free at its action
// and sample / stop with the rest in place, and every set containing the stuck partition that is
// free there contains it (the closure is the smallest). The fallback's detached sets (trapped_key)
// leave without the stuck partition, which can leave after them.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "engine/plan/action_syntax.h"
#include "engine/plan/peeling.h"
#include "engine/plan/plan_text.h"
#include "engine/plan/suggestions.h"
#include "sample_prep_util.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

// Whether part m, moving with `key` at k, is blocked by part q (the raw relations of SPEC §3.6–3.7).
bool blocks(const StaticInfo& info, int m, const ActionKey& key, int k, int q) {
  const PartActions& a = info.actions[m];
  if (key.type == ActionType::Singular) {
    for (const SingularAction& s : a.singular)
      if (singularKey(s.dir) == key)
        for (const SingularBlocker& b : s.blockers)
          if (b.part == q && ((b.mask >> k) & 1)) return true;
    return false;
  }
  for (const DualAction& d : a.dual) {
    if (!(dualKey(d.primary, d.secondary) == key)) continue;
    for (const PrimaryBlocker& b : d.primaryBlockers)
      if (b.part == q && b.firstBlockedStop <= k) return true;
    for (const SecondaryBlocker& b : d.secondaryBlockers)
      if (b.part == q)
        for (const StopRange& r : b.stops)
          if (r.first <= k && k <= r.last) return true;
  }
  return false;
}

bool hasKey(const StaticInfo& info, int m, const ActionKey& key) {
  for (const SingularAction& s : info.actions[m].singular)
    if (singularKey(s.dir) == key) return true;
  for (const DualAction& d : info.actions[m].dual)
    if (dualKey(d.primary, d.secondary) == key) return true;
  return false;
}

// The fused parts `inside` are free at (key, k) given the parts present: every part has the action
// and no present part outside blocks any of them.
bool freeTogether(const StaticInfo& info, const std::vector<int>& inside, const std::vector<char>& present,
                  const ActionKey& key, int k) {
  for (int m : inside) {
    if (info.fixed[m] || !hasKey(info, m, key)) return false;
    for (int q = 0; q < static_cast<int>(present.size()); ++q)
      if (present[q] && std::find(inside.begin(), inside.end(), q) == inside.end() && blocks(info, m, key, k, q))
        return false;
  }
  return true;
}

// Whether X, alone or fused with some present top partitions, is free at some action of X and
// sample / stop with the `present` parts in place (brute force over every subset).
bool freeableSomehow(const StaticInfo& info, const Planner& p, int x, const std::vector<char>& present) {
  const PartitionTree& t = p.tree();
  std::vector<int> others;
  for (int y : t.node(PartitionTree::kRoot).children)
    if (y != x && present[t.node(y).parts[0]]) others.push_back(y);
  REQUIRE(others.size() < 12);
  for (const ActionKey& key : p.actionsOf(x)) {
    const int count = key.type == ActionType::Singular ? info.params.res * info.params.res : info.params.stops;
    for (int k = 0; k < count; ++k)
      for (unsigned mask = 0; mask < (1u << others.size()); ++mask) {
        std::vector<int> set = t.node(x).parts;
        for (std::size_t i = 0; i < others.size(); ++i)
          if ((mask >> i) & 1) set.insert(set.end(), t.node(others[i]).parts.begin(), t.node(others[i]).parts.end());
        if (freeTogether(info, set, present, key, k)) return true;
      }
  }
  return false;
}

// A problem where peeling stalls often: each movable part has two or three singular actions
// (of the four directions randomSynthetic uses) and one dual one, each blocked by one or two
// random parts (singular: full mask or one random sample cleared; dual: the chain from a random
// stop, the turn blocked before it); part 0 is fixed.
SyntheticScene interlocked(int n, std::mt19937& rng) {
  SyntheticScene sc = rowOfCubes(n, 1, "p", 8);
  StaticInfo& info = sc.info;
  std::uniform_real_distribution<double> u(0, 1);
  const std::vector<Vec3> dirs = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()};
  const int res = info.params.res, stops = info.params.stops;
  for (int i = 1; i < n; ++i) {
    auto blockers = [&] {
      std::vector<int> js;
      const int count = 1 + static_cast<int>(u(rng) < 0.4);
      while (static_cast<int>(js.size()) < count) {
        const int j = static_cast<int>(rng() % static_cast<unsigned>(n));
        if (j != i && std::find(js.begin(), js.end(), j) == js.end()) js.push_back(j);
      }
      std::sort(js.begin(), js.end());
      return js;
    };
    const int first = static_cast<int>(rng() % 4), count = 2 + static_cast<int>(u(rng) < 0.5);
    for (int d = 0; d < count; ++d) {
      SingularAction sa{dirs[(first + d) % 4], {}};
      for (int j : blockers()) {
        SampleMask m = fullMask(res);
        if (u(rng) < 0.2) m &= ~(SampleMask{1} << (rng() % static_cast<unsigned>(res * res)));
        sa.blockers.push_back({j, m});
      }
      info.actions[i].singular.push_back(sa);
    }
    DualAction da{dirs[first], dirs[(first + 2) % 4], {}, {}};
    for (int j : blockers()) {
      // j ends the chain at a random stop and blocks the turn at every stop before it (at all of
      // them, or all but one: then that stop is free of j)
      const int end = 1 + static_cast<int>(rng() % static_cast<unsigned>(stops - 1));
      da.primaryBlockers.push_back({j, end});
      if (u(rng) < 0.8) da.secondaryBlockers.push_back({j, {{0, stops - 1}}});
      else if (end > 1) da.secondaryBlockers.push_back({j, {{1, stops - 1}}});
    }
    info.actions[i].dual.push_back(da);
  }
  return sc;
}

}  // namespace

TEST_CASE("fused_pair (Fig. 3.5): the interlocked combs are suggested, and fused they come out") {
  const PreparedSample& s = preparedSample("fused_pair");
  Planner p(s.as, s.info);
  const int b = *p.partitionByPartName("B"), c = *p.partitionByPartName("C");
  p.setRequired(b, true);
  const PlanResult stuck = p.plan();
  REQUIRE_FALSE(stuck.solved);
  REQUIRE_FALSE(stuck.suggestions.empty());
  const FusionSuggestion& first = stuck.suggestions.front();
  CHECK(first.stuck == b);
  CHECK(first.partitions == std::vector<int>{c});
  CHECK(first.connected);
  CHECK(first.frees == std::vector<int>{b});
  CHECK(actionKeyText(first.key) == "S(+x)");  // the only way out of the tunnel
  const std::string sentence = suggestionSentence(first, p.tree(), s.as);
  CHECK(sentence.find("fuse B with C") == 0);
  CHECK(sentence.find("S(+x)") != std::string::npos);

  const std::vector<int> fused = fuseSuggestions(p);
  REQUIRE(fused.size() == 1);
  const PlanResult& solved = p.plan();
  CHECK(solved.solved);
  CHECK(solved.suggestions.empty());
  // {B, C} along +x, then B off C inside it (the fused partition is planned as usual).
  REQUIRE(solved.sequence.size() >= 2);
  CHECK(solved.sequence.front().partition == fused[0]);
  CHECK(solved.sequence.back().partition == b);
  REQUIRE(p.undo());  // one undoable edit
  CHECK_FALSE(p.plan().solved);
}

TEST_CASE("trapped_key: no set holding the key can leave, the combs are detached first, then the key lifts out") {
  const PreparedSample& s = preparedSample("trapped_key");
  Planner p(s.as, s.info);
  const int b = *p.partitionByPartName("B"), c = *p.partitionByPartName("C"), d = *p.partitionByPartName("D");
  p.setRequired(d, true);
  const PlanResult stuck = p.plan();
  REQUIRE_FALSE(stuck.solved);
  REQUIRE_FALSE(stuck.suggestions.empty());
  const FusionSuggestion& first = stuck.suggestions.front();
  CHECK(first.detach);
  CHECK(first.stuck == d);
  CHECK(first.partitions == std::vector<int>{b, c});
  CHECK(first.fused() == std::vector<int>{b, c});
  CHECK(first.frees == std::vector<int>{d});
  CHECK(first.connected);
  CHECK(actionKeyText(first.key) == "S(+x)");
  const std::string sentence = suggestionSentence(first, p.tree(), s.as);
  CHECK(sentence.find("fuse B and C: together they leave along S(+x)") == 0);
  CHECK(sentence.find("after which D can come out") != std::string::npos);

  const std::vector<int> fused = fuseSuggestions(p);
  REQUIRE(fused.size() == 1);
  const PlanResult& solved = p.plan();
  REQUIRE(solved.solved);
  // {B, C} along +x, then D up through the roof; B and C stay fused (nothing required inside).
  REQUIRE(solved.sequence.size() == 2);
  CHECK(solved.sequence[0].partition == fused[0]);
  CHECK(solved.sequence[1].partition == d);
  CHECK(actionKeyText(solved.sequence[1].action.key) == "S(+z)");
  CHECK(replayCollision(p, solved).empty());
}

TEST_CASE("every suggestion is free at its action with the rest in place, and the smallest such set") {
  std::mt19937 rng(20261220);
  int checked = 0, stuckPlans = 0;
  int without = 0, detached = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const int n = 4 + static_cast<int>(rng() % 6);
    SyntheticScene sc = interlocked(n, rng);
    Planner p(sc.as, sc.info);
    const int target = static_cast<int>(rng() % static_cast<unsigned>(n));
    if (sc.info.fixed[target]) continue;
    p.setRequired(p.tree().leafOf(target), true);
    const PlanResult& plan = p.plan();
    if (plan.solved) continue;
    ++stuckPlans;
    // Parts present where peeling stalled: all but the removed ones (the tree is flat here unless
    // unities fused some parts; the closure works on partitions, the oracle on their parts).
    std::vector<char> present(n, 1);
    for (const PeelingPhase& ph : plan.peeling)
      for (const Actor& a : ph.actors)
        for (int q : p.tree().node(a.partition).parts) present[q] = 0;
    for (const FusionSuggestion& sg : plan.suggestions) {
      CAPTURE(trial);
      const PartitionTree& t = p.tree();
      REQUIRE(t.node(sg.stuck).parent == PartitionTree::kRoot);
      if (sg.detach) {
        // The fallback: the set leaves without the stuck partition, and then some set holding
        // the stuck one (perhaps it alone) can leave at some action and sample / stop.
        std::vector<int> set;
        std::vector<char> after = present;
        for (int y : sg.partitions) {
          CHECK(y != sg.stuck);
          CHECK(t.node(y).parent == PartitionTree::kRoot);
          for (int q : t.node(y).parts) {
            set.push_back(q);
            after[q] = 0;
          }
        }
        CHECK(freeTogether(sc.info, set, present, sg.key, sg.k));
        CHECK(freeableSomehow(sc.info, p, sg.stuck, after));
        ++detached;
        continue;
      }
      std::vector<int> inside = t.node(sg.stuck).parts;
      for (int y : sg.partitions) {
        CHECK(t.node(y).parent == t.node(sg.stuck).parent);  // siblings: fusable
        inside.insert(inside.end(), t.node(y).parts.begin(), t.node(y).parts.end());
      }
      CHECK(freeTogether(sc.info, inside, present, sg.key, sg.k));
      // Smallest: every free set of present top partitions holding the stuck one contains it.
      std::vector<int> others;
      for (int y : t.node(PartitionTree::kRoot).children)
        if (y != sg.stuck && present[t.node(y).parts[0]]) others.push_back(y);
      std::sort(others.begin(), others.end());
      REQUIRE(others.size() < 12);
      for (unsigned mask = 0; mask < (1u << others.size()); ++mask) {
        std::vector<int> set = t.node(sg.stuck).parts, chosen;
        for (std::size_t i = 0; i < others.size(); ++i)
          if ((mask >> i) & 1) {
            chosen.push_back(others[i]);
            set.insert(set.end(), t.node(others[i]).parts.begin(), t.node(others[i]).parts.end());
          }
        if (!freeTogether(sc.info, set, present, sg.key, sg.k)) continue;
        CHECK(std::includes(chosen.begin(), chosen.end(), sg.partitions.begin(), sg.partitions.end()));
      }
      ++checked;
    }
    // Complete: a stuck partition without a suggestion has no free set at any action and k.
    for (const Problem& pr : plan.problems) {
      if (pr.reason != "stuck") continue;
      const int x = pr.partition;
      if (std::any_of(plan.suggestions.begin(), plan.suggestions.end(),
                      [&](const FusionSuggestion& sg) { return sg.stuck == x && !sg.detach; }))
        continue;
      ++without;
      const PartitionTree& t = p.tree();
      std::vector<int> others;
      for (int y : t.node(PartitionTree::kRoot).children)
        if (y != x && present[t.node(y).parts[0]]) others.push_back(y);
      for (const ActionKey& key : p.actionsOf(x)) {
        const int count = key.type == ActionType::Singular ? sc.info.params.res * sc.info.params.res : sc.info.params.stops;
        for (int k = 0; k < count; ++k)
          for (unsigned mask = 1; mask < (1u << others.size()); ++mask) {
            std::vector<int> set = t.node(x).parts;
            for (std::size_t i = 0; i < others.size(); ++i)
              if ((mask >> i) & 1) set.insert(set.end(), t.node(others[i]).parts.begin(), t.node(others[i]).parts.end());
            CAPTURE(trial);
            CHECK_FALSE(freeTogether(sc.info, set, present, key, k));
          }
      }
    }
  }
  MESSAGE(stuckPlans << " stuck plans, " << checked << " suggestions checked, " << without
                     << " stuck partitions without one (checked: none exists), " << detached
                     << " detachments checked");
  CHECK(stuckPlans > 100);
  CHECK(checked > 50);
  CHECK(without > 10);
  CHECK(detached > 5);
}

TEST_CASE("fuseSuggestions stops when nothing helps: a part held by a fixed one gets no suggestion") {
  HandScene h(3);
  h.fix(0);
  h.singular(1, Vec3::UnitX(), {0});  // p1 is held by the fixed p0 along its only action
  h.singular(2, Vec3::UnitX(), {});
  Planner p(h.as, h.info);
  p.setRequired(*p.partitionByPartName("p1"), true);
  const PlanResult r = p.plan();
  REQUIRE_FALSE(r.solved);
  CHECK(r.suggestions.empty());
  CHECK(fuseSuggestions(p).empty());
  CHECK(p.plan() == r);  // no edit was made
}
