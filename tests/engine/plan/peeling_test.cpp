// Peeling: the event-driven PeelingRun against the naive oracle on random problems, and the
// freedom rules of SPEC §4 on hand-made static information.
#include <doctest/doctest.h>

#include "engine/plan/peeling.h"
#include "engine/core/error.h"
#include "engine/plan/planner.h"
#include "naive_peeling_oracle.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

// Random designations, fusions and erasures on a synthetic scene.
void randomProblem(Planner& p, std::mt19937& rng) {
  const int n = static_cast<int>(p.assembly().parts.size());
  std::uniform_int_distribution<int> part(0, n - 1);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 1 + n / 10; ++k) {
    const int x = p.tree().leafOf(part(rng));
    if (p.tree().node(x).parent == PartitionTree::kRoot) p.setRequired(x, true);
  }
  for (int k = 0; k < n / 6; ++k) {
    const int a = p.tree().leafOf(part(rng)), b = p.tree().leafOf(part(rng));
    if (a != b && p.tree().node(a).parent == p.tree().node(b).parent) p.fuse({a, b});
  }
  for (int k = 0; k < n / 5; ++k) {
    const int x = p.tree().leafOf(part(rng));
    const auto keys = p.actionsOf(x);
    if (keys.empty()) continue;
    const ActionKey key = keys[rng() % keys.size()];
    Designation d{key, std::nullopt, std::nullopt};
    if (key.type == ActionType::Singular && u(rng) < 0.5) d.sample = static_cast<int>(rng() % 9);
    if (key.type == ActionType::Dual && u(rng) < 0.5) d.stop = static_cast<int>(rng() % 10);
    if (u(rng) < 0.5) p.designate(x, d);
    else {
      const int b = p.tree().leafOf(part(rng));
      try {
        p.eraseRelation(x, key, b);
      } catch (const Error&) {
      }
    }
  }
}

}  // namespace

TEST_CASE("event-driven peeling equals the naive oracle on random problems") {
  std::mt19937 rng(5);
  int solved = 0, total = 0;
  for (int it = 0; it < 60; ++it) {
    const int n = 6 + static_cast<int>(rng() % 40);
    SyntheticScene s = randomSynthetic(n, rng, 1 + static_cast<int>(rng() % 3));
    Planner p(s.as, s.info);
    randomProblem(p, rng);
    PeelingRun run(p.index(), p.state());
    const auto fast = run.peel();
    bool naiveSolved = false;
    const auto naive = naivePeel(p.index(), p.state(), naiveSolved);
    CHECK(fast == naive);
    CHECK(run.solved() == naiveSolved);
    solved += naiveSolved;
    ++total;
  }
  CHECK(solved > 5);          // both outcomes occur
  CHECK(total - solved > 5);
}

namespace {

// Three parts on a line with hand-made blocking: part 0 moves +z against blockers 1 and 2.
struct Hand {
  Assembly as;
  StaticInfo info;
  Hand() {
    as = buildScene({{"a", {{Vec3(0, 0, 0), Vec3(1, 1, 1)}}}, {"b", {{Vec3(2, 0, 0), Vec3(3, 1, 1)}}}, {"c", {{Vec3(4, 0, 0), Vec3(5, 1, 1)}}}});
    info.params.res = 3;
    info.params.stops = 10;
    info.diameter = as.diameter;
    info.delta = as.diameter / 10;
    info.fixed.assign(3, false);
    info.separator.assign(3, false);
    info.actions.resize(3);
    for (int i = 1; i < 3; ++i) info.actions[i].singular.push_back({Vec3::UnitX(), {}});  // b, c free
  }
};

}  // namespace

TEST_CASE("singular freedom: free iff some sample is clear of every active blocker at once (OR of masks)") {
  Hand h;
  // b blocks samples 0..3 and the centre (4), c blocks 5..8: every sample hit by someone.
  h.info.actions[0].singular.push_back({Vec3::UnitZ(), {{1, 0x1F}, {2, 0x1E0}}});
  {
    Planner p(h.as, h.info);
    p.setRequired(1, true);
    p.setRequired(2, true);
    p.setRequired(3, true);  // wait for a: it can only go once b or c is gone
    const PlanResult& r = p.plan();
    REQUIRE(r.solved);
    REQUIRE(r.peeling.size() == 2);
    CHECK(r.peeling[0].actors.size() == 2);
    CHECK(r.peeling[1].actors[0].partition == 1);
  }
  // With c's mask leaving sample 8 clear, a is free at once, on sample 8 (centre 4 is blocked).
  h.info.actions[0].singular[0].blockers[1].mask = 0x0E0;
  Planner p(h.as, h.info);
  p.setRequired(1, true);
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  REQUIRE(r.peeling.size() == 1);
  CHECK(r.peeling[0].actors[0].action.sample == 8);
  CHECK(r.sequence.size() == 1);
  CHECK(r.sequence[0].dependencies.empty());
}

TEST_CASE("dual freedom: a stop below every active primary blocker with an empty secondary set") {
  Hand h;
  DualAction d{Vec3::UnitZ(), Vec3::UnitX(), {{1, 3}}, {{2, {{0, 1}, {3, 9}}}}};
  h.info.actions[0].dual.push_back(d);
  {
    // b limits the chain to stops 0..2; c blocks 0, 1 and 3..9: stop 2 is free.
    Planner p(h.as, h.info);
    p.setRequired(1, true);
    const PlanResult& r = p.plan();
    REQUIRE(r.solved);
    CHECK(r.peeling[0].actors[0].action.type == ActionType::Dual);
    CHECK(r.peeling[0].actors[0].action.stop == 2);
    CHECK(r.sequence[0].dependencies.empty());
  }
  // Now c also blocks stop 2: a must wait for b (reach stop 10? no: stops 3..9 are c's) or c.
  h.info.actions[0].dual[0].secondaryBlockers[0].stops = {{0, 9}};
  Planner p(h.as, h.info);
  p.setRequired(1, true);
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  REQUIRE(r.peeling.size() == 2);
  CHECK(r.peeling[1].actors[0].action.stop == 0);  // smallest free stop once c is gone
  REQUIRE(r.sequence.size() == 2);
  CHECK(r.sequence[0].partition == 3);  // c's removal is the one a needed
  // Designating stop 5 needs b gone too (primary) as well as c.
  const auto key = p.findAction(1, ActionType::Dual, {Vec3::UnitZ(), Vec3::UnitX()});
  REQUIRE(key);
  p.designate(1, Designation{*key, std::nullopt, 5});
  const PlanResult& r2 = p.plan();
  REQUIRE(r2.solved);
  CHECK(r2.sequence.back().action.stop == 5);
  CHECK(r2.sequence.back().dependencies == std::vector<int>{2, 3});
}

TEST_CASE("dual stop states: unreachable past the nearest primary blocker, blocked by secondaries, else free") {
  Hand h;
  DualAction d{Vec3::UnitZ(), Vec3::UnitX(), {{1, 3}}, {{2, {{0, 1}, {5, 9}}}}};
  h.info.actions[0].dual.push_back(d);
  Planner p(h.as, h.info);
  const auto key = p.findAction(1, ActionType::Dual, {Vec3::UnitZ(), Vec3::UnitX()});
  REQUIRE(key);
  using S = StopState;
  {
    // b's first blocked stop is 3; c blocks 0, 1 (and 5..9, out of reach): only stop 2 is free.
    const PeelingRun run(p.index(), p.state());
    CHECK(run.dualStopStates(1, *key) == std::vector<S>{S::Blocked, S::Blocked, S::Free, S::Unreachable, S::Unreachable,
                                                        S::Unreachable, S::Unreachable, S::Unreachable, S::Unreachable,
                                                        S::Unreachable});
    CHECK(run.dualStopStates(1, singularKey(Vec3::UnitX())).empty());  // not a dual action
  }
  // With the relation to b erased the whole chain is reachable; c still blocks its stops.
  p.eraseRelation(1, *key, 2);
  const PeelingRun run(p.index(), p.state());
  CHECK(run.dualStopStates(1, *key) == std::vector<S>{S::Blocked, S::Blocked, S::Free, S::Free, S::Free, S::Blocked,
                                                      S::Blocked, S::Blocked, S::Blocked, S::Blocked});
  // Each stop state agrees with designating that stop.
  for (int k = 0; k < 10; ++k) {
    ProblemState st = p.state();
    st.tree.node(1).designated = Designation{*key, std::nullopt, k};
    CHECK(PeelingRun(p.index(), st).evaluate(1).has_value() == (run.dualStopStates(1, *key)[k] == S::Free));
  }
}

TEST_CASE("singular is preferred over dual, then the action that leaves BB0 soonest (Alg. 4.3)") {
  Hand h;
  h.info.actions[0].dual.push_back({Vec3::UnitZ(), Vec3::UnitX(), {}, {}});
  h.info.actions[0].singular.push_back({Vec3::UnitX(), {}});   // long way out of BB0 (x spans 0..5)
  h.info.actions[0].singular.push_back({-Vec3::UnitX(), {}});  // a is at the −x end: short
  Planner p(h.as, h.info);
  p.setRequired(1, true);
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  CHECK(r.sequence[0].action.type == ActionType::Singular);
  CHECK(r.sequence[0].action.dir.isApprox(-Vec3::UnitX()));
}

TEST_CASE("only siblings block a child, fixed parts block only children of P0") {
  Hand h;
  h.info.fixed[2] = true;
  h.info.actions[2] = {};
  // a's only action is blocked by b and by the fixed c.
  h.info.actions[0].singular.push_back({Vec3::UnitZ(), {{1, fullMask(3)}, {2, fullMask(3)}}});
  h.info.actions[1].singular[0].blockers = {};
  h.info.actions[1].singular.push_back({Vec3::UnitZ(), {}});
  Planner p(h.as, h.info);
  p.setRequired(1, true);
  CHECK_FALSE(p.plan().solved);  // c is fixed and always there
  // Fuse a and b, give the pair an action c does not block: a is then freed from b inside it.
  const int ab = p.fuse({1, 2});
  CHECK(p.actionsOf(ab).size() == 1);  // +z: the only action both have (b's +x is not a's)
  CHECK_FALSE(p.plan().solved);        // the pair's +z is blocked by c through a
  // Now a also has +x (blocked by b) and −x (blocked by the fixed c). The pair leaves along +x;
  // inside it only the sibling b blocks, so a leaves along −x although c is still there.
  h.info.actions[0].singular.push_back({Vec3::UnitX(), {{1, fullMask(3)}}});
  h.info.actions[0].singular.push_back({-Vec3::UnitX(), {{2, fullMask(3)}}});
  Planner q(h.as, h.info);
  q.setRequired(1, true);
  const int ab2 = q.fuse({1, 2});
  const PlanResult& r = q.plan();
  REQUIRE(r.solved);
  REQUIRE(r.sequence.size() == 2);
  CHECK(r.sequence.front().partition == ab2);
  CHECK(r.sequence.front().action.dir.isApprox(Vec3::UnitX()));
  CHECK(r.sequence.back().partition == 1);
  CHECK(r.sequence.back().action.dir.isApprox(-Vec3::UnitX()));
  CHECK(r.sequence.back().dependencies == std::vector<int>{ab2});
  // b holds no required part, so it is never taken out of the pair (Alg. 4.2).
  CHECK(r.peeledCount() == 2);
}
