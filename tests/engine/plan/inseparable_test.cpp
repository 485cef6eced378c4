// Issue 17: a required partition stuck inside a removed partition makes that partition the target
// (engine/plan/inseparable.h), and the diagnosis's lead (the fewest partitions whose removal would
// free a stuck one). HandScene-made static information, and random problems against oracles written
// from the definitions (naive peeling; subsets of blockers tried by erasing their relations).
#include <doctest/doctest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "engine/plan/peeling.h"
#include "engine/plan/plan_json.h"
#include "engine/plan/plan_text.h"
#include "engine/plan/planner.h"
#include "naive_peeling_oracle.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

// Parts 0, 1, 2 block each other along +z and +x (a unity cluster); part 3 lies over them.
HandScene unityUnderLid() {
  HandScene h(4);
  for (int i = 0; i < 3; ++i) {
    std::vector<int> others;
    for (int j = 0; j < 3; ++j)
      if (j != i) others.push_back(j);
    others.push_back(3);
    h.singular(i, Vec3::UnitZ(), others);
    h.singular(i, Vec3::UnitX(), others);
  }
  h.singular(3, Vec3::UnitZ(), {});
  h.info.unities = {{0, 1}, {1, 2}};
  return h;
}

// Random static information (scene_util) where the parts of each unity pair block each other in
// most actions, as real unities do, and other blocking is sparser, so that required parts inside
// fused partitions get stuck there as often as they come out.
SyntheticScene interlockedSynthetic(int n, std::mt19937& rng) {
  SyntheticScene s = randomSynthetic(n, rng, 1 + static_cast<int>(rng() % 2));
  std::uniform_real_distribution<double> u(0, 1);
  for (PartActions& pa : s.info.actions) {
    for (SingularAction& a : pa.singular)
      a.blockers.erase(std::remove_if(a.blockers.begin(), a.blockers.end(), [&](const auto&) { return u(rng) < 0.5; }),
                       a.blockers.end());
    for (DualAction& d : pa.dual)
      d.secondaryBlockers.erase(std::remove_if(d.secondaryBlockers.begin(), d.secondaryBlockers.end(),
                                               [&](const auto&) { return u(rng) < 0.5; }),
                                d.secondaryBlockers.end());
  }
  const SampleMask full = fullMask(s.info.params.res);
  for (auto [a, b] : s.info.unities)
    for (auto [x, y] : {std::pair{a, b}, std::pair{b, a}}) {
      if (s.info.fixed[x] || u(rng) < 0.3) continue;
      auto other = [y = y](const auto& b) { return b.part == y; };  // one entry per blocker part
      for (SingularAction& sa : s.info.actions[x].singular) {
        sa.blockers.erase(std::remove_if(sa.blockers.begin(), sa.blockers.end(), other), sa.blockers.end());
        sa.blockers.push_back({y, full});
      }
      for (DualAction& d : s.info.actions[x].dual) {
        auto& sec = d.secondaryBlockers;
        sec.erase(std::remove_if(sec.begin(), sec.end(), other), sec.end());
        sec.push_back({y, {{0, s.info.params.stops - 1}}});
      }
    }
  return s;
}

// Every movable part blocked in each of its actions by one to three others (random sample masks,
// primary stops and secondary ranges): no part is free at first, so freeing sets have members.
SyntheticScene blockedSynthetic(std::mt19937& rng) {
  SyntheticScene s = rowOfCubes(7, 1, "q", 16);
  std::uniform_int_distribution<int> other(0, 6), stop(0, 15), count(1, 3);
  const std::vector<Vec3> dirs = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  for (int i = 1; i < 7; ++i) {
    auto blockers = [&] {
      std::set<int> b;
      for (int k = count(rng); k > 0; --k)
        if (int q = other(rng); q != i) b.insert(q);
      if (b.empty()) b.insert(i == 1 ? 2 : 1);
      return b;
    };
    for (const Vec3& d : dirs) {
      SingularAction a{d, {}};
      // Mostly the whole frustum, so the part is blocked unless every blocker of a sample goes.
      for (int q : blockers()) a.blockers.push_back({q, rng() % 4 ? fullMask(3) : SampleMask((rng() % 511) + 1)});
      s.info.actions[i].singular.push_back(a);
    }
    DualAction da{Vec3::UnitX(), Vec3::UnitZ(), {}, {}};
    for (int q : blockers()) {
      if (rng() % 2) da.primaryBlockers.push_back({q, 1 + stop(rng)});
      const int first = rng() % 4 ? 0 : stop(rng);
      da.secondaryBlockers.push_back({q, {{first, rng() % 4 ? 15 : std::min(15, first + stop(rng))}}});
    }
    s.info.actions[i].dual.push_back(da);
  }
  return s;
}

}  // namespace

TEST_CASE("a required part inside a unity: the unity is removed as one step, the part comes out with it") {
  HandScene h = unityUnderLid();
  Planner p(h.as, h.info);
  const int unity = p.tree().node(p.tree().leafOf(1)).parent;
  REQUIRE(unity != PartitionTree::kRoot);
  p.setRequired(p.tree().leafOf(1), true);
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  REQUIRE(r.inseparable.size() == 1);
  const InseparableSet& s = r.inseparable[0];
  CHECK(s.target == unity);
  CHECK(s.stuck == std::vector<int>{p.tree().leafOf(1)});
  CHECK(s.required == std::vector<int>{p.tree().leafOf(1)});
  CHECK(s.together == std::vector<int>{0, 1, 2});
  REQUIRE(r.sequence.size() == 2);  // the lid, then the unity
  CHECK(r.sequence[0].partition == p.tree().leafOf(3));
  CHECK(r.sequence[1].partition == unity);
  CHECK(r.problems.empty());
  CHECK(inseparableSentence(s, p.tree(), h.as) ==
        "p1 comes out together with p0 and p2 (they cannot be separated by the evaluated motions)");
  const nlohmann::json j = planJson(r, p.tree(), h.as, h.info.delta);
  CHECK(j["solved"] == true);
  CHECK(j["sequence"][1]["inseparable"] == true);
  CHECK(j["sequence"][1]["parts"] == nlohmann::json::array({"p0", "p1", "p2"}));
  CHECK_FALSE(j["sequence"][0].contains("inseparable"));
  CHECK(j["inseparable"][0]["required"] == nlohmann::json::array({"p1"}));
  CHECK(r == p.planState(p.state()));
}

TEST_CASE("a unity that cannot leave is stuck, and the diagnosis leads with its sentence") {
  HandScene h = unityUnderLid();
  h.fix(3);  // the lid never leaves
  Planner p(h.as, h.info);
  p.setRequired(p.tree().leafOf(1), true);
  const PlanResult& r = p.plan();
  CHECK_FALSE(r.solved);
  CHECK(r.inseparable.empty());  // stuck under P0: nothing encloses it that could leave
  REQUIRE_FALSE(r.problems.empty());
  const Problem& lead = r.problems[0];
  CHECK(lead.reason == "stuck");
  CHECK(lead.mostBlocking == p.tree().leafOf(3));
  CHECK(lead.mostBlockingCount == 2);
  CHECK_FALSE(lead.freedAction);  // only the fixed lid blocks it
  CHECK(problemSentence(lead, p.tree(), h.as) ==
        "{p0, p1, p2} is stuck: p3 blocks both its actions; only fixed parts hold it in every action (p3 is fixed): "
        "unfix what should move, erase a wrong blocking relation, or give it an extended motion");
  CHECK(lead.fixedBlockers == std::vector<int>{p.tree().leafOf(3)});
  // The table under it: both actions have the same blocker, one line.
  const auto groups = groupByBlockers(lead);
  REQUIRE(groups.size() == 1);
  CHECK(blockerGroupText(groups[0], p.tree(), h.as) == "p3 (2 actions): S(+z) S(+x)");
}

TEST_CASE("a required part with a designated action is not taken out with its unity") {
  HandScene h = unityUnderLid();
  Planner p(h.as, h.info);
  const int leaf = p.tree().leafOf(1);
  p.setRequired(leaf, true);
  p.designate(leaf, Designation{singularKey(Vec3::UnitZ()), std::nullopt, std::nullopt});
  const PlanResult& r = p.plan();
  CHECK_FALSE(r.solved);
  CHECK(r.inseparable.empty());
  REQUIRE_FALSE(r.problems.empty());
  CHECK(r.problems[0].partition == leaf);
  CHECK(r.problems[0].reason == "stuck");
  // Removing its two siblings would free it along the designated +z.
  CHECK(r.problems[0].freedByRemoving == std::vector<int>{p.tree().leafOf(0), p.tree().leafOf(2)});
  CHECK(
      problemSentence(r.problems[0], p.tree(), h.as) ==
      "p1 is stuck: p0 blocks its only action; removing p0 and p2 (or fusing it with them) would free it along S(+z)");
}

TEST_CASE("inside a fused partition, what can leave it does, and the rest stays with the stuck required part") {
  // a (0) and b (1) block each other; c (2) leaves them along +y; d (3) lies over all three.
  HandScene h(4);
  h.singular(0, Vec3::UnitZ(), {1, 3});
  h.singular(1, Vec3::UnitZ(), {0, 3});
  h.singular(2, Vec3::UnitZ(), {3});
  h.singular(2, Vec3::UnitY(), {});
  h.singular(3, Vec3::UnitZ(), {});
  Planner p(h.as, h.info);
  const int f = p.fuse({p.tree().leafOf(0), p.tree().leafOf(1), p.tree().leafOf(2)});
  p.setRequired(p.tree().leafOf(0), true);
  p.setRequired(p.tree().leafOf(2), true);
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  REQUIRE(r.inseparable.size() == 1);
  CHECK(r.inseparable[0].target == f);
  CHECK(r.inseparable[0].together == std::vector<int>{0, 1});  // c came out of it on its own
  std::vector<int> steps;
  for (const SequenceStep& s : r.sequence) steps.push_back(s.partition);
  CHECK(steps == std::vector<int>{p.tree().leafOf(3), f, p.tree().leafOf(2)});
  CHECK(inseparableSentence(r.inseparable[0], p.tree(), h.as) ==
        "p0 comes out together with p1 (they cannot be separated by the evaluated motions)");
}

TEST_CASE("solved with inseparable sets exactly when naive peeling leaves every required partition inside one") {
  std::mt19937 rng(17);
  int viaSets = 0, stuck = 0, plain = 0;
  for (int it = 0; it < 80; ++it) {
    const int n = 6 + static_cast<int>(rng() % 20);
    SyntheticScene s = interlockedSynthetic(n, rng);
    Planner p(s.as, s.info);               // fuses the random unities
    for (int k = 0; k < 1 + n / 8; ++k) {  // half of them in unities, where there are any
      int q = static_cast<int>(rng() % n);
      if (!s.info.unities.empty() && rng() % 2) {
        const auto& pair = s.info.unities[rng() % s.info.unities.size()];
        q = rng() % 2 ? pair.first : pair.second;
      }
      if (!s.info.fixed[q]) p.setRequired(p.tree().leafOf(q), true);
    }
    const PartitionTree& t = p.tree();
    bool anyRequired = false;
    for (const PartitionNode& nd : t.nodes()) anyRequired = anyRequired || (nd.alive && nd.required);
    if (!anyRequired) continue;
    bool naiveSolved = false;
    const auto phases = naivePeel(p.index(), p.state(), naiveSolved);
    std::set<int> removed;
    for (const PeelingPhase& ph : phases)
      for (const Actor& a : ph.actors) removed.insert(a.partition);
    // Settled: the outermost partition on the way down to it that was not removed has a removed
    // parent (not P0) and no motion of its own.
    bool oracle = true;
    std::set<int> targets;
    for (const PartitionNode& nd : t.nodes()) {
      if (!nd.alive || !nd.required || removed.count(nd.id)) continue;
      std::vector<int> chain;
      for (int x = nd.id; x != PartitionTree::kRoot; x = t.node(x).parent) chain.push_back(x);
      int top = -1;
      for (auto it2 = chain.rbegin(); it2 != chain.rend(); ++it2)
        if (!removed.count(*it2)) {
          top = *it2;
          break;
        }
      const PartitionNode& tn = t.node(top);
      const bool settled = tn.parent != PartitionTree::kRoot && !tn.designated && !tn.extendedLegs;
      oracle = oracle && settled;
      if (settled) targets.insert(tn.parent);
    }
    const PlanResult& r = p.plan();
    CHECK(r.solved == oracle);
    if (r.solved) {
      std::set<int> got;
      for (const InseparableSet& set : r.inseparable) got.insert(set.target);
      CHECK(got == targets);
      std::set<int> inSequence;
      for (const SequenceStep& st : r.sequence) inSequence.insert(st.partition);
      for (int target : targets) CHECK(inSequence.count(target));
    }
    (r.solved ? (r.inseparable.empty() ? plain : viaSets) : stuck) += 1;
  }
  MESSAGE(plain << " solved plainly, " << viaSets << " with inseparable sets, " << stuck << " stuck");
  CHECK(viaSets > 3);  // all outcomes occur
  CHECK(stuck > 3);
  CHECK(plain > 3);
}

TEST_CASE("the smallest freeing set is the fewest sibling partitions whose removal frees the partition") {
  std::mt19937 rng(3);
  int found = 0, none = 0, fusable = 0;
  for (int it = 0; it < 25; ++it) {
    SyntheticScene s = blockedSynthetic(rng);
    Planner p(s.as, s.info);
    const ProblemState base = p.state();
    PeelingRun run(p.index(), base);  // nothing removed: every sibling in place
    for (int x : base.tree.node(PartitionTree::kRoot).children) {
      if (s.info.fixed[x - 1]) continue;
      const PeelingRun::FreeingSet f = run.smallestFreeingSet(x);
      // Oracle: erase every relation of x with the parts of a subset, fewest first.
      std::vector<int> others;
      for (int y : base.tree.node(PartitionTree::kRoot).children)
        if (y != x && !s.info.fixed[y - 1]) others.push_back(y);
      auto freesWhenGone = [&](const std::vector<int>& gone) {
        ProblemState st = base;
        for (const ActionKey& key : run.actionKeys(x))
          for (int y : gone)
            for (int q : base.tree.node(y).parts) st.erased.push_back({x - 1, key, q});
        std::sort(st.erased.begin(), st.erased.end());
        st.erased.erase(std::unique(st.erased.begin(), st.erased.end()), st.erased.end());
        return PeelingRun(p.index(), st).evaluate(x).has_value();
      };
      int smallest = -1;
      for (std::size_t size = 0; size <= others.size() && smallest < 0; ++size)
        for (unsigned m = 0; m < (1u << others.size()) && smallest < 0; ++m) {
          if (std::size_t(__builtin_popcount(m)) != size) continue;
          std::vector<int> gone;
          for (std::size_t k = 0; k < others.size(); ++k)
            if ((m >> k) & 1) gone.push_back(others[k]);
          if (freesWhenGone(gone)) smallest = static_cast<int>(size);
        }
      CAPTURE(x);
      CHECK(f.key.has_value() == (smallest >= 0));
      if (smallest >= 0) {
        CHECK(static_cast<int>(f.partitions.size()) == smallest);
        CHECK(freesWhenGone(f.partitions));
        ++found;
        if (f.fusionFrees) {  // the claim holds: X fused with the set is free
          ProblemState st = base;
          std::vector<int> ids = f.partitions;
          ids.push_back(x);
          const int fused = st.tree.fuse(ids);
          CHECK(PeelingRun(p.index(), st).evaluate(fused).has_value());
          ++fusable;
        }
      } else {
        ++none;
      }
    }
  }
  MESSAGE(found << " partitions with a freeing set (" << fusable << " also by fusing), " << none
                << " held by fixed parts alone");
  CHECK(found > 10);
  CHECK(fusable > 3);
}
