// Incremental replanning (the peel replay of Planner::plan) against planning from scratch: random
// edit sequences on random small problems, with several edits between plans, undo/redo bursts and
// jumps to unrelated states; after every plan the incremental result must equal a fresh plan of
// the same state exactly. Scenes are both the random synthetic ones and "chains", where blockers
// are near neighbours so peeling takes many phases and most of a replay is reused.
#include <doctest/doctest.h>

#include <algorithm>

#include "engine/core/error.h"
#include "engine/plan/planner.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

// Parts on a line; an action along +x is blocked by a few parts to the right, along −x by parts
// to the left, the others by random near neighbours; some blockers mask only part of the
// frustum, dual chains have near primary blockers and secondary stop ranges.
SyntheticScene chainSynthetic(int n, std::mt19937& rng, int fixedCount) {
  SyntheticScene s = rowOfCubes(n, fixedCount, "c", 24);
  StaticInfo& info = s.info;
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> stop(0, info.params.stops - 1), f(1, info.params.stops);
  const std::vector<Vec3> dirs = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  auto near = [&](int i, int lo, int hi, double p, auto&& add) {
    for (int j = i + lo; j <= i + hi; ++j)
      if (j != i && j >= 0 && j < n && u(rng) < p) add(j);
  };
  for (int i = 0; i < n; ++i) {
    if (info.fixed[i]) continue;
    PartActions& pa = info.actions[i];
    for (std::size_t k = 0; k < dirs.size(); ++k) {
      if (k > 0 && u(rng) < 0.2) continue;  // every part has +x: peeling can eat the chain from the right
      SingularAction sa{dirs[k], {}};
      const int lo = k == 0 ? 1 : -3, hi = k == 1 ? -1 : 3;
      for (int j = std::max(0, i + lo); j <= std::min(n - 1, i + hi); ++j) {
        // The next part along ±x always blocks fully: peeling along the chain takes many phases.
        const bool next = (k == 0 && j == i + 1) || (k == 1 && j == i - 1);
        if (j == i || (!next && u(rng) >= 0.6)) continue;
        const SampleMask m = next || u(rng) < 0.85 ? fullMask(3) : (SampleMask(rng()) & fullMask(3));
        if (m) sa.blockers.push_back({j, m});
      }
      pa.singular.push_back(sa);
    }
    for (int k = 0; k < 2; ++k) {
      if (u(rng) < 0.3) continue;
      DualAction da{dirs[k], dirs[2 + k], {}, {}};
      near(i, -2, 4, 0.5, [&](int j) { da.primaryBlockers.push_back({j, f(rng)}); });
      near(i, -3, 3, 0.5, [&](int j) {
        std::vector<StopRange> r;
        if (u(rng) < 0.8) r.push_back({0, info.params.stops - 1});  // a wall along the secondary
        for (int at = r.empty() ? stop(rng) : info.params.stops; at < info.params.stops;) {
          const int len = 1 + static_cast<int>(u(rng) * 6);
          r.push_back({at, std::min(info.params.stops - 1, at + len - 1)});
          at += len + 1 + static_cast<int>(u(rng) * 8);
        }
        da.secondaryBlockers.push_back({j, r});
      });
      pa.dual.push_back(da);
    }
  }
  for (int k = 0; k < n / 10; ++k) {
    const int a = static_cast<int>(rng() % n), b = static_cast<int>(rng() % n);
    if (a != b) info.unities.push_back({std::min(a, b), std::max(a, b)});
  }
  std::sort(info.unities.begin(), info.unities.end());
  info.unities.erase(std::unique(info.unities.begin(), info.unities.end()), info.unities.end());
  return s;
}

int randomAlive(const Planner& p, std::mt19937& rng) {
  const int nodes = static_cast<int>(p.tree().nodes().size());
  for (int k = 0; k < 30; ++k) {
    const int x = 1 + static_cast<int>(rng() % (nodes - 1));
    if (p.tree().valid(x)) return x;
  }
  return p.tree().leafOf(static_cast<int>(rng() % p.assembly().parts.size()));
}

// One random edit (required flags most often, as a user does); false when it was refused.
bool randomEdit(Planner& p, std::mt19937& rng) {
  const int n = static_cast<int>(p.assembly().parts.size());
  try {
    switch (rng() % 12) {
      case 0:
      case 1:
      case 2: {  // keep about two required partitions
        std::vector<int> required;
        for (const PartitionNode& nd : p.tree().nodes())
          if (nd.alive && nd.required) required.push_back(nd.id);
        const int x = required.size() >= 2 && rng() % 3 ? required[rng() % required.size()] : randomAlive(p, rng);
        p.setRequired(x, !p.tree().node(x).required);
        return true;
      }
      case 3: {
        const int x = randomAlive(p, rng);
        const auto keys = p.actionsOf(x);
        if (keys.empty()) return false;
        Designation d{keys[rng() % keys.size()], std::nullopt, std::nullopt};
        if (rng() % 3 == 0) {
          if (d.key.type == ActionType::Singular) d.sample = static_cast<int>(rng() % 9);
          else d.stop = static_cast<int>(rng() % p.info().params.stops);
        }
        p.designate(x, d);
        return true;
      }
      case 4: {  // mostly undo an earlier designation, so that not every problem ends up stuck
        std::vector<int> designated;
        for (const PartitionNode& nd : p.tree().nodes())
          if (nd.alive && (nd.designated || nd.extendedLegs)) designated.push_back(nd.id);
        const int x = designated.empty() || rng() % 4 == 0 ? randomAlive(p, rng) : designated[rng() % designated.size()];
        if (p.tree().node(x).extendedLegs) p.clearExtendedMotion(x);
        else p.clearDesignation(x);
        return true;
      }
      case 5:
      case 6: {  // fuse two or three siblings
        const int a = randomAlive(p, rng);
        const auto& sib = p.tree().node(p.tree().node(a).parent).children;
        if (sib.size() < 3) return false;
        std::vector<int> pick{a, sib[rng() % sib.size()]};
        if (rng() % 2) pick.push_back(sib[rng() % sib.size()]);
        std::sort(pick.begin(), pick.end());
        pick.erase(std::unique(pick.begin(), pick.end()), pick.end());
        if (pick.size() < 2 || pick.size() == sib.size()) return false;
        p.fuse(pick);
        return true;
      }
      case 7: {
        const int x = randomAlive(p, rng);
        if (p.tree().isLeaf(x)) return false;
        if (rng() % 2) p.collapse(x);
        else p.flatten(x);
        return true;
      }
      case 8: {
        int q = static_cast<int>(rng() % n);
        for (int k = 0; k < n && rng() % 2; ++k)  // prefer releasing a part fixed earlier
          if (p.state().plannerFixed[(q + k) % n]) {
            q = (q + k) % n;
            break;
          }
        if (p.info().fixed[q]) return false;
        p.setPlannerFixed(q, !p.state().plannerFixed[q]);
        return true;
      }
      case 9: {
        const int x = randomAlive(p, rng), b = randomAlive(p, rng);
        const auto keys = p.actionsOf(x);
        if (keys.empty() || x == b) return false;
        p.eraseRelation(x, keys[rng() % keys.size()], b);
        return true;
      }
      case 10: {
        const int x = randomAlive(p, rng);
        if (rng() % 2 && p.tree().node(x).extendedLegs) {
          p.clearExtendedMotion(x);
        } else {
          std::vector<int> blockers;
          for (int k = static_cast<int>(rng() % 3); k > 0; --k) blockers.push_back(static_cast<int>(rng() % n));
          std::sort(blockers.begin(), blockers.end());
          blockers.erase(std::unique(blockers.begin(), blockers.end()), blockers.end());
          p.setExtendedMotion(x, {Vec3(0, 0, 1), Vec3(0, 1, 0)}, blockers);
        }
        return true;
      }
      default:
        return rng() % 2 ? p.undo() : p.redo();
    }
  } catch (const Error&) {
    return false;
  }
}

void requireSomething(Planner& p, std::mt19937& rng) {
  for (int k = 0; k < 2; ++k) {
    const int q = static_cast<int>(rng() % p.assembly().parts.size());
    if (!p.info().fixed[q]) p.setRequired(*p.partitionByPartName(p.assembly().parts[q].name), true);
  }
}

}  // namespace

TEST_CASE("incremental replanning equals a fresh plan after every random edit sequence") {
  std::mt19937 rng(20261213);
  int plans = 0, changedPlans = 0, replayed = 0, solved = 0, unsolved = 0, cheaper = 0;
  std::size_t phases = 0;
  for (int run = 0; run < 200; ++run) {
    const bool chain = run % 3 != 2;
    const int n = chain ? 12 + static_cast<int>(rng() % 70) : 8 + static_cast<int>(rng() % 24);
    SyntheticScene s = chain ? chainSynthetic(n, rng, 1 + static_cast<int>(rng() % 2)) : randomSynthetic(n, rng, 1);
    Planner p(s.as, s.info);
    requireSomething(p, rng);
    std::vector<ProblemState> seen{p.state()};
    p.plan();
    for (int k = 0; k < 50; ++k) {
      // Up to three edits between plans (the replay must cope with accumulated changes).
      const int edits = 1 + static_cast<int>(rng() % 3);
      for (int e = 0; e < edits; ++e) randomEdit(p, rng);
      if (rng() % 10 == 0) p.setState(seen[rng() % seen.size()]);  // a jump to an unrelated state
      const bool changed = !(p.state() == seen.back());  // else plan() may be the cached one
      seen.push_back(p.state());
      const PlanResult& incremental = p.plan();
      const PlanResult fresh = p.planState(p.state());
      ++plans;
      phases += incremental.peeling.size();
      changedPlans += changed;
      replayed += changed && p.lastPlanStats().replayed;
      (incremental.solved ? solved : unsolved) += 1;
      REQUIRE(incremental == fresh);
      // And a fresh planner (no memo at all) agrees; count how often the replay was cheaper.
      Planner scratch(s.as, s.info);
      scratch.setState(p.state());
      CHECK(scratch.plan() == incremental);
      CHECK_FALSE(scratch.lastPlanStats().replayed);
      cheaper += p.lastPlanStats().evaluations <= scratch.lastPlanStats().evaluations;
    }
  }
  MESSAGE(plans << " plans (" << solved << " solved, " << unsolved << " unsolved), " << changedPlans
                << " after a change of state, all of them replayed: " << replayed << "; " << cheaper
                << " with no more evaluations than a fresh peel; " << double(phases) / plans << " phases on average");
  CHECK(replayed == changedPlans);
  CHECK(solved > plans / 10);
  CHECK(unsolved > plans / 10);
}

TEST_CASE("requiring a partition that peeling removes anyway replays the peel without evaluations") {
  std::mt19937 rng(7);
  SyntheticScene s = chainSynthetic(40, rng, 1);
  Planner p(s.as, s.info);
  // Require the root-level partition whose peel takes the most phases.
  int deepest = -1;
  std::size_t most = 0;
  for (int x : p.tree().node(PartitionTree::kRoot).children) {
    ProblemState st = p.state();
    st.tree.node(x).required = true;
    const std::size_t phases = p.planState(st).peeling.size();
    if (phases > most) deepest = x, most = phases;
  }
  p.setRequired(deepest, true);
  const std::vector<PeelingPhase> peel = p.plan().peeling;
  const std::size_t freshEvaluations = p.lastPlanStats().evaluations;
  CHECK_FALSE(p.lastPlanStats().replayed);
  REQUIRE(peel.size() >= 3);
  // A partition removed in a middle phase: requiring it changes no evaluation input and no
  // observation, and it is freed before the peel ends, so every phase is copied.
  int early = -1;
  for (const Actor& a : peel[peel.size() / 2].actors)
    if (!p.tree().node(a.partition).required) early = a.partition;
  REQUIRE(early >= 0);
  p.setRequired(early, true);
  const PlanResult& r = p.plan();
  CHECK(p.lastPlanStats().replayed);
  CHECK(p.lastPlanStats().evaluations == 0);
  CHECK(freshEvaluations > 0);
  CHECK(r == p.planState(p.state()));
  CHECK(r.peeling == peel);
}
