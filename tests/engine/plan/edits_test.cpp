// Edits: every edit is undoable and redoable, and replanning after any sequence of edits equals
// planning the same state from scratch in a fresh planner. Partition-tree rules.
#include <doctest/doctest.h>

#include "engine/core/error.h"
#include "engine/plan/planner.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

// One random edit; returns false when the drawn edit did not apply (rules) and nothing changed.
bool randomEdit(Planner& p, std::mt19937& rng) {
  const int n = static_cast<int>(p.assembly().parts.size());
  const int nodes = static_cast<int>(p.tree().nodes().size());
  std::uniform_int_distribution<int> part(0, n - 1), node(1, nodes - 1);
  auto alive = [&] {
    for (int k = 0; k < 20; ++k) {
      const int x = node(rng);
      if (p.tree().valid(x)) return x;
    }
    return p.tree().leafOf(part(rng));
  };
  try {
    switch (rng() % 9) {
      case 0: {
        const int x = alive();
        p.setRequired(x, !p.tree().node(x).required);
        return true;
      }
      case 1: {
        const int x = alive();
        const auto keys = p.actionsOf(x);
        if (keys.empty()) return false;
        p.designate(x, Designation{keys[rng() % keys.size()], std::nullopt, std::nullopt});
        return true;
      }
      case 2:
        p.clearDesignation(alive());
        return true;
      case 3: {
        const int a = alive();
        const auto& sib = p.tree().node(p.tree().node(a).parent).children;
        if (sib.size() < 3) return false;
        std::vector<int> pick{a, sib[rng() % sib.size()]};
        if (pick[0] == pick[1]) return false;
        p.fuse(pick);
        return true;
      }
      case 4: {
        const int x = alive();
        if (p.tree().isLeaf(x)) return false;
        p.collapse(x);
        return true;
      }
      case 5: {
        const int x = rng() % 3 == 0 ? 0 : alive();
        if (p.tree().isLeaf(x)) return false;
        p.flatten(x);
        return true;
      }
      case 6: {
        const int q = part(rng);
        if (p.info().fixed[q]) return false;
        p.setPlannerFixed(q, !p.state().plannerFixed[q]);
        return true;
      }
      case 7: {
        const int x = alive(), b = alive();
        const auto keys = p.actionsOf(x);
        if (keys.empty() || x == b) return false;
        p.eraseRelation(x, keys[rng() % keys.size()], b);
        return true;
      }
      default: {
        const int x = alive();
        const std::vector<int> blockers{part(rng)};
        p.setExtendedMotion(x, {Vec3(0, 0, 1), Vec3(1, 0, 0)}, blockers);
        return true;
      }
    }
  } catch (const Error&) {
    return false;
  }
}

}  // namespace

TEST_CASE("replanning after random edits equals planning from scratch, undo/redo restore states") {
  std::mt19937 rng(3);
  for (int run = 0; run < 12; ++run) {
    SyntheticScene s = randomSynthetic(10 + static_cast<int>(rng() % 30), rng, 2);
    Planner p(s.as, s.info);
    const ProblemState initial = p.state();
    std::vector<ProblemState> history{initial};
    for (int k = 0; k < 40; ++k) {
      const ProblemState before = p.state();
      if (!randomEdit(p, rng)) {
        CHECK(p.state() == before);  // a refused edit changes nothing
        continue;
      }
      history.push_back(p.state());
      const PlanResult& incremental = p.plan();
      Planner fresh(s.as, s.info);
      fresh.setState(p.state());
      CHECK(fresh.plan() == incremental);
      CHECK(p.planState(p.state()) == incremental);
      if (rng() % 5 == 0) {  // undo then redo in the middle of the sequence
        REQUIRE(p.undo());
        CHECK(p.state() == history[history.size() - 2]);
        CHECK(p.plan() == p.planState(history[history.size() - 2]));
        REQUIRE(p.redo());
        CHECK(p.state() == history.back());
      }
    }
    // Undo everything: back to the initial partitioning.
    for (std::size_t k = history.size() - 1; k > 0; --k) {
      REQUIRE(p.undo());
      CHECK(p.state() == history[k - 1]);
    }
    CHECK_FALSE(p.undo());
    CHECK(p.state() == initial);
    while (p.redo()) {
    }
    CHECK(p.state() == history.back());
  }
}

TEST_CASE("partition tree rules: fuse siblings only, collapse and flatten restore the parts") {
  PartitionTree t(5);
  CHECK_THROWS_AS(t.fuse({1}), Error);
  CHECK_THROWS_AS(t.fuse({0, 1}), Error);
  const int a = t.fuse({1, 2});
  CHECK(t.node(a).parts == std::vector<int>{0, 1});
  CHECK_THROWS_AS(t.fuse({1, 3}), Error);  // 1 is now inside a, 3 is not
  const int b = t.fuse({a, 3});
  CHECK(t.node(b).parts == std::vector<int>{0, 1, 2});
  CHECK(t.depth(1) == 3);
  CHECK(t.childOfAncestorContaining(0, 1) == b);
  t.flatten(b);
  CHECK_FALSE(t.valid(a));
  CHECK(t.node(b).children == std::vector<int>{1, 2, 3});
  t.collapse(b);
  CHECK_FALSE(t.valid(b));
  CHECK(t.node(0).children == std::vector<int>{1, 2, 3, 4, 5});
  CHECK_THROWS_AS(t.collapse(1), Error);
  CHECK_THROWS_AS(t.collapse(0), Error);
  // Unity clusters are fused transitively.
  PartitionTree u(6);
  u.fuseUnities({{0, 1}, {1, 2}, {4, 5}});
  CHECK(u.node(0).children.size() == 3);  // {0,1,2}, {3}, {4,5}
  // fromNodes rebuilds the same tree and refuses broken ones.
  CHECK(PartitionTree::fromNodes(6, u.nodes()) == u);
  auto broken = u.nodes();
  broken[1].parent = 4;
  CHECK_THROWS_AS(PartitionTree::fromNodes(6, broken), Error);
}

TEST_CASE("edits refuse what breaks the rules and leave the state unchanged") {
  std::mt19937 rng(9);
  SyntheticScene s = randomSynthetic(8, rng, 1);
  Planner p(s.as, s.info);
  const ProblemState before = p.state();
  CHECK_THROWS_AS(p.setRequired(0, true), Error);
  CHECK_THROWS_AS(p.setRequired(99, true), Error);
  CHECK_THROWS_AS(p.setPlannerFixed(0, false), Error);  // fixed in preprocessing
  CHECK_THROWS_AS(p.designate(1, Designation{dualKey(Vec3(0.3, 0.3, 0.9), Vec3(1, 0, 0)), {}, {}}), Error);
  CHECK_THROWS_AS(p.setExtendedMotion(2, {}, {}), Error);
  CHECK(p.state() == before);
  CHECK_FALSE(p.canUndo());
}
