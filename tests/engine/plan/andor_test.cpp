// AND/OR graph (thesis §3.1.4, Table 3.1; engine/plan/andor.h): the fast enumeration against a
// brute force over every subset on random small problems, and the thesis's counts for Blocks
// 3×2×2 and 64×1×1.
#include <doctest/doctest.h>

#include <functional>
#include <random>
#include <set>

#include "engine/core/error.h"
#include "engine/core/task.h"
#include "engine/plan/andor.h"
#include "engine/plan/plan_types.h"
#include "sample_prep_util.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

using Set = std::set<int>;

bool connectedOracle(const Set& s, const std::vector<std::pair<int, int>>& contacts) {
  if (s.empty()) return false;
  Set reach{*s.begin()};
  for (bool grew = true; grew;) {
    grew = false;
    for (auto [a, b] : contacts)
      for (auto [x, y] : {std::pair{a, b}, std::pair{b, a}})
        if (reach.count(x) && s.count(y) && reach.insert(y).second) grew = true;
  }
  return reach == s;
}

// `moving` leaves `still` along an action that every part of `moving` has: a singular one at a
// sample where none of them is blocked by a part of `still`, or a dual one at a stop every part
// reaches (k below each first blocked stop) with no secondary blocker there.
bool leavesOracle(const StaticInfo& info, const Set& moving, const Set& still, bool withDual) {
  const int samples = info.params.res * info.params.res;
  for (const SingularAction& lead : info.actions[*moving.begin()].singular) {
    const ActionKey key = singularKey(lead.dir);
    for (int k = 0; k < samples; ++k) {
      bool ok = true;
      for (int a : moving) {
        const SingularAction* act = nullptr;
        for (const SingularAction& s : info.actions[a].singular)
          if (singularKey(s.dir) == key) act = &s;
        if (!act) {
          ok = false;
          break;
        }
        for (const SingularBlocker& b : act->blockers)
          if (still.count(b.part) && ((b.mask >> k) & 1)) ok = false;
      }
      if (ok) return true;
    }
  }
  if (!withDual) return false;
  for (const DualAction& lead : info.actions[*moving.begin()].dual) {
    const ActionKey key = dualKey(lead.primary, lead.secondary);
    for (int k = 0; k < info.params.stops; ++k) {
      bool ok = true;
      for (int a : moving) {
        const DualAction* act = nullptr;
        for (const DualAction& d : info.actions[a].dual)
          if (dualKey(d.primary, d.secondary) == key) act = &d;
        if (!act) {
          ok = false;
          break;
        }
        for (const PrimaryBlocker& b : act->primaryBlockers)
          if (still.count(b.part) && k >= b.firstBlockedStop) ok = false;
        for (const SecondaryBlocker& b : act->secondaryBlockers)
          for (const StopRange& r : b.stops)
            if (still.count(b.part) && r.first <= k && k <= r.last) ok = false;
      }
      if (ok) return true;
    }
  }
  return false;
}

// Every subset of every reached node, recursively from the root.
std::pair<std::uint64_t, std::uint64_t> bruteForce(const StaticInfo& info, const Set& root, bool withDual) {
  std::set<Set> seen{root};
  std::uint64_t arcs = 0;
  std::function<void(const Set&)> visit = [&](const Set& node) {
    const std::vector<int> v(node.begin(), node.end());
    const int m = static_cast<int>(v.size());
    for (unsigned bits = 1; bits + 1 < (1u << m); bits += 2) {  // holds v[0], not everything
      Set a, b;
      for (int i = 0; i < m; ++i) ((bits >> i) & 1 ? a : b).insert(v[i]);
      if (!connectedOracle(a, info.contacts) || !connectedOracle(b, info.contacts)) continue;
      if (!leavesOracle(info, a, b, withDual) && !leavesOracle(info, b, a, withDual)) continue;
      ++arcs;
      for (const Set* child : {&a, &b})
        if (seen.insert(*child).second) visit(*child);
    }
  };
  visit(root);
  return {arcs, seen.size()};
}

}  // namespace

TEST_CASE("AND/OR partitionings equal a brute force over every subset on random problems") {
  std::mt19937 rng(4242);
  NullTaskContext quiet;
  int nonTrivial = 0;
  for (int scene = 0; scene < 60; ++scene) {
    const int n = 3 + scene % 7;
    SyntheticScene s = randomSynthetic(n, rng, scene % 3 == 0 ? 1 : 0);
    // Random contacts on top of the row's: denser graphs give more connected splits.
    std::uniform_int_distribution<int> part(0, n - 1);
    std::set<std::pair<int, int>> contacts(s.info.contacts.begin(), s.info.contacts.end());
    for (int k = 0; k < n; ++k) {
      const int a = part(rng), b = part(rng);
      if (a != b) contacts.insert({std::min(a, b), std::max(a, b)});
    }
    s.info.contacts.assign(contacts.begin(), contacts.end());
    std::vector<int> all;
    for (int p = 0; p < n; ++p) all.push_back(p);
    CAPTURE(scene);
    for (bool dual : {false, true}) {
      CAPTURE(dual);
      AndOrOptions options;
      options.dual = dual;
      const AndOrGraph g = buildAndOrGraph(s.info, all, options, quiet);
      const auto [arcs, nodes] = bruteForce(s.info, Set(all.begin(), all.end()), dual);
      CHECK(g.partitionings == arcs);
      CHECK(g.nodes == nodes);
      if (arcs > 3) ++nonTrivial;
    }
  }
  CHECK(nonTrivial >= 40);  // the scenes do exercise the enumeration
}

TEST_CASE("AND/OR graph of Blocks 3x2x2 and 64x1x1: the thesis's Table 3.1 counts") {
  NullTaskContext quiet;
  for (const auto& [name, expected] : {std::pair<std::string, std::uint64_t>{"blocks_3x2x2", 176422},
                                       std::pair<std::string, std::uint64_t>{"blocks_64x1x1", 43680}}) {
    CAPTURE(name);
    const PreparedSample& s = preparedSample(name);
    std::vector<int> all;
    for (std::size_t p = 0; p < s.as.parts.size(); ++p) all.push_back(static_cast<int>(p));
    AndOrOptions options;
    options.keepArcs = 5;
    options.dual = false;  // Table 3.1: singular translations
    const AndOrGraph g = buildAndOrGraph(s.info, all, options, quiet);
    CHECK(g.partitionings == expected);
    REQUIRE(g.arcs.size() == 5);
    for (const AndOrArc& a : g.arcs) {
      CHECK((a.left | a.right) == a.node);
      CHECK((a.left & a.right) == 0);
      CHECK((a.left & (a.node & (~a.node + 1))) != 0);  // the node's lowest part is on the left
    }
  }
  // 64 × 1 × 1: every interval of the row is a node, C(65, 3) splits (thesis: 43,680).
}

TEST_CASE("AND/OR graph refuses roots of more than 64 parts with the reason") {
  std::mt19937 rng(1);
  const SyntheticScene s = randomSynthetic(70, rng);
  std::vector<int> all;
  for (int p = 0; p < 70; ++p) all.push_back(p);
  NullTaskContext quiet;
  CHECK_THROWS_WITH_AS(buildAndOrGraph(s.info, all, {}, quiet), doctest::Contains("at most 64"), Error);
}
