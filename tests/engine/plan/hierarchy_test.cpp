// Dependency hierarchy (Alg. 4.4): direct minus indirect blockers, layers as late as possible,
// parent before child, and the pruned sequence's invariants on random problems.
#include <doctest/doctest.h>

#include <set>

#include "engine/plan/hierarchy.h"
#include "engine/plan/planner.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

Actor actor(int id) {
  Actor a;
  a.partition = id;
  a.action.key = singularKey(Vec3::UnitZ());
  return a;
}

}  // namespace

TEST_CASE("Alg. 4.4: indirect blockers are not dependencies, layers are as late as possible") {
  PartitionTree tree(6);  // leaves 1..6
  // Peeling: phase 0 {1, 2, 5}, phase 1 {3}, phase 2 {4, 6}.
  std::vector<PeelingPhase> peeling{{{actor(1), actor(2), actor(5)}}, {{actor(3)}}, {{actor(4), actor(6)}}};
  // 4 (required) needs 3 and 1; 3 needs 1. So 1 is only an indirect blocker of 4.
  // 6 (required) needs 2. 5 needs nothing and nobody needs it: pruned.
  std::map<int, std::vector<int>> blockers{{1, {}}, {2, {}}, {5, {}}, {3, {1}}, {4, {1, 3}}, {6, {2}}};
  std::vector<int> groups(6, 0);
  HierarchyInput in{&peeling, &blockers, {4, 6}, &tree, &groups};
  PlanResult out;
  buildHierarchy(in, out);
  REQUIRE(out.layers.size() == 3);
  CHECK(out.layers[0] == std::vector<int>{4, 6});
  CHECK(out.layers[1] == std::vector<int>{2, 3});  // 2 as late as possible: just before 6
  CHECK(out.layers[2] == std::vector<int>{1});
  REQUIRE(out.sequence.size() == 5);
  for (const SequenceStep& s : out.sequence) {
    if (s.partition == 4) CHECK(s.dependencies == std::vector<int>{3});
    if (s.partition == 3) CHECK(s.dependencies == std::vector<int>{1});
    CHECK(s.partition != 5);
  }
  CHECK(out.phases.front() == std::vector<int>{1});
  CHECK(out.phases.back() == std::vector<int>{4, 6});
}

TEST_CASE("a required partition another required one depends on sits above it") {
  PartitionTree tree(3);
  std::vector<PeelingPhase> peeling{{{actor(1)}}, {{actor(2)}}};
  std::map<int, std::vector<int>> blockers{{1, {}}, {2, {1}}};
  std::vector<int> groups(3, 0);
  HierarchyInput in{&peeling, &blockers, {1, 2}, &tree, &groups};
  PlanResult out;
  buildHierarchy(in, out);
  REQUIRE(out.layers.size() == 2);
  CHECK(out.layers[0] == std::vector<int>{2});
  CHECK(out.layers[1] == std::vector<int>{1});
}

TEST_CASE("pruned plans on random problems: dependencies come earlier, every step is needed") {
  std::mt19937 rng(21);
  int checked = 0;
  for (int it = 0; it < 40; ++it) {
    SyntheticScene s = randomSynthetic(10 + static_cast<int>(rng() % 40), rng, 1);
    Planner p(s.as, s.info);
    for (int k = 0; k < 3; ++k) {
      const int x = p.tree().leafOf(static_cast<int>(rng() % s.as.parts.size()));
      if (p.tree().node(x).parent == 0) p.setRequired(x, true);
    }
    const PlanResult& r = p.plan();
    if (!r.solved) continue;
    ++checked;
    std::map<int, int> phaseOf, layerOf;
    for (const SequenceStep& st : r.sequence) {
      phaseOf[st.partition] = st.phase;
      layerOf[st.partition] = st.layer;
    }
    std::map<int, std::set<int>> dependents;
    for (const SequenceStep& st : r.sequence)
      for (int d : st.dependencies) {
        REQUIRE(phaseOf.count(d));
        CHECK(phaseOf[d] < st.phase);
        dependents[d].insert(st.partition);
      }
    for (const SequenceStep& st : r.sequence) {
      if (p.tree().node(st.partition).required && !dependents.count(st.partition)) CHECK(st.layer == 0);
      if (!p.tree().node(st.partition).required) CHECK(dependents.count(st.partition));
      int expected = 0;  // one above the highest dependent
      for (int d : dependents[st.partition]) expected = std::max(expected, layerOf[d] + 1);
      CHECK(st.layer == expected);
    }
    CHECK(r.sequence.size() <= r.peeledCount());
  }
  CHECK(checked > 10);
}
