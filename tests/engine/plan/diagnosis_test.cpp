// Failure diagnosis (§3.4.3) on hand-made static information: futile designated actions, circular
// designated actions, problem partitions behind designated ones, and erasing a relation.
#include <doctest/doctest.h>

#include <algorithm>

#include "engine/core/error.h"
#include "engine/plan/planner.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

const Problem* find(const PlanResult& r, int partition, const std::string& reason) {
  for (const Problem& p : r.problems)
    if (p.partition == partition && p.reason == reason) return &p;
  return nullptr;
}

}  // namespace

TEST_CASE("a designated action through a fixed part is futile") {
  HandScene h(3);
  h.fix(2);
  h.singular(0, Vec3::UnitZ(), {2});
  h.singular(0, Vec3::UnitX(), {});
  Planner p(h.as, h.info);
  p.setRequired(1, true);
  CHECK(p.plan().solved);
  p.designate(1, Designation{singularKey(Vec3::UnitZ()), std::nullopt, std::nullopt});
  const PlanResult& r = p.plan();
  CHECK_FALSE(r.solved);
  const Problem* f = find(r, 1, "futile");
  REQUIRE(f);
  CHECK(f->blockers == std::vector<int>{3});
  CHECK(find(r, 1, "stuck"));
}

TEST_CASE("designated actions that block each other are a circular dependency, erasing a relation breaks it") {
  HandScene h(3);
  h.singular(0, Vec3::UnitZ(), {1});
  h.singular(0, Vec3::UnitX(), {});
  h.singular(1, Vec3::UnitZ(), {0});
  h.singular(1, Vec3::UnitX(), {});
  Planner p(h.as, h.info);
  p.setRequired(1, true);
  p.designate(1, Designation{singularKey(Vec3::UnitZ()), std::nullopt, std::nullopt});
  p.designate(2, Designation{singularKey(Vec3::UnitZ()), std::nullopt, std::nullopt});
  const PlanResult& r = p.plan();
  CHECK_FALSE(r.solved);
  REQUIRE(find(r, 1, "circular"));
  REQUIRE(find(r, 2, "circular"));
  CHECK(find(r, 1, "circular")->blockers == std::vector<int>{2});
  // The user erases "part 1 blocks part 0 along +z": part 0 goes first, then 1 is free.
  p.eraseRelation(1, singularKey(Vec3::UnitZ()), 2);
  const PlanResult& r2 = p.plan();
  REQUIRE(r2.solved);
  CHECK(r2.sequence.size() == 1);
  CHECK_THROWS_AS(p.eraseRelation(1, singularKey(Vec3::UnitZ()), 2), Error);  // nothing left to erase
  REQUIRE(p.undo());
  CHECK_FALSE(p.plan().solved);
}

TEST_CASE("following designated blockers leads to the irremovable partition without one") {
  HandScene h(4);
  h.singular(0, Vec3::UnitZ(), {1});  // required 0 designated +z, blocked by 1
  h.singular(0, Vec3::UnitX(), {});
  h.singular(1, Vec3::UnitZ(), {2});  // 1 designated +z, blocked by 2
  h.singular(2, Vec3::UnitZ(), {3});  // 2 has no designation and is stuck behind 3
  h.singular(3, Vec3::UnitZ(), {2});  // and 3 behind 2
  Planner p(h.as, h.info);
  p.setRequired(1, true);
  p.designate(1, Designation{singularKey(Vec3::UnitZ()), std::nullopt, std::nullopt});
  p.designate(2, Designation{singularKey(Vec3::UnitZ()), std::nullopt, std::nullopt});
  const PlanResult& r = p.plan();
  CHECK_FALSE(r.solved);
  const Problem* stuck = find(r, 1, "stuck");
  REQUIRE(stuck);
  REQUIRE(stuck->perAction.size() == 1);  // only the designated action is listed
  CHECK(stuck->perAction[0].blockers == std::vector<int>{2});
  const Problem* pr = find(r, 3, "problem");
  REQUIRE(pr);
  CHECK(pr->blockers == std::vector<int>{4});
  CHECK_FALSE(find(r, 2, "problem"));  // 2 has a designated action: followed, not blamed
}

TEST_CASE("a stuck required partition without a designation: designated blockers are followed, not blamed") {
  HandScene h(4);
  h.fix(3);
  h.singular(0, Vec3::UnitZ(), {1, 2});  // required 0 (no designation) is held by 1 and 2
  h.singular(1, Vec3::UnitZ(), {3});     // 1 designated +z through the fixed part 3: futile
  h.singular(1, Vec3::UnitX(), {});
  h.singular(2, Vec3::UnitZ(), {0});     // 2 has no designation and is stuck behind 0
  Planner p(h.as, h.info);
  p.setRequired(1, true);
  CHECK_FALSE(p.plan().solved);  // 2 holds 0 and 0 holds 2
  p.designate(2, Designation{singularKey(Vec3::UnitZ()), std::nullopt, std::nullopt});
  const PlanResult& r = p.plan();
  CHECK_FALSE(r.solved);
  const Problem* stuck = find(r, 1, "stuck");
  REQUIRE(stuck);
  CHECK(stuck->blockers == std::vector<int>{2, 3});
  const Problem* futile = find(r, 2, "futile");
  REQUIRE(futile);
  CHECK(futile->blockers == std::vector<int>{4});
  CHECK_FALSE(find(r, 2, "problem"));
  CHECK(find(r, 3, "problem"));  // undesignated and irremovable behind the required one
  CHECK(r == p.planState(p.state()));
}
