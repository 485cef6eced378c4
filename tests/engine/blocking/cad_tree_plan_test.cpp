// Issue 21: AS1's file structure is the initial partition tree, and a first plan is never stuck
// because of it. Each l-bracket assembly's bolts pass through the plate with their nuts below it,
// so neither it nor its nut-bolt assemblies can leave as one: the planner dissolves them, says
// so, and every plan (l-bracket_1, and every part on its own as `dismantle plan` does by default)
// is solved and replays on the shrunk meshes with the start of each leg counted.
#include <doctest/doctest.h>

#include <algorithm>

#include "engine/io/load.h"
#include "engine/plan/planner.h"
#include "plan_replay_util.h"
#include "relation_check_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

struct As1 {
  Assembly as;
  StaticInfo info;
  std::vector<PlacedShape> shapes;
};

const As1& as1() {
  static const As1 model = [] {
    As1 m;
    m.as = loadAssembly(testDataDir() + "/step_as1-oc-214/derived/as1-oc-214.glb");
    m.info = preprocessDefault(m.as, "as1");
    m.shapes = placedShrunkShapes(m.as, m.info);
    return m;
  }();
  return model;
}


}  // namespace

TEST_CASE("AS1: the planner starts from the file's tree, l-bracket_1 is planned with the stuck subassemblies dissolved") {
  const As1& m = as1();
  Planner p(m.as, m.info);
  for (const char* name : {"rod-assembly_1", "l-bracket-assembly_1", "l-bracket-assembly_2", "nut-bolt-assembly_1",
                           "nut-bolt-assembly_3#2"})
    CHECK_MESSAGE(p.tree().findNamed(name) >= 0, name);
  const int bracket = *p.partitionByPartName("l-bracket_1");
  p.setRequired(bracket, true);
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  std::vector<std::string> dissolved;
  for (const DissolvedPartition& d : r.dissolved) dissolved.push_back(d.name);
  MESSAGE("dissolved: " << dissolved.size() << ", " << r.sequence.size() << " steps");
  CHECK(std::find(dissolved.begin(), dissolved.end(), "l-bracket-assembly_1") != dissolved.end());
  CHECK(p.tree().findNamed("l-bracket-assembly_1") < 0);
  CHECK(replay(p, r, m.shapes, 1e-9 * m.info.diameter).empty());
}

TEST_CASE("AS1: every part required on its own is solved and replays, whatever the file's tree") {
  const As1& m = as1();
  int withDissolved = 0;
  for (const Part& part : m.as.parts) {
    if (m.info.fixed[std::size_t(part.index)]) continue;
    Planner p(m.as, m.info);
    p.setRequired(p.tree().leafOf(part.index), true);
    const PlanResult& r = p.plan();
    CHECK_MESSAGE(r.solved, part.name);
    withDissolved += !r.dissolved.empty();
    const std::string hit = replay(p, r, m.shapes, 1e-9 * m.info.diameter);
    CHECK_MESSAGE(hit.empty(), part.name << ": " << hit);
  }
  MESSAGE(withDissolved << " of " << m.as.parts.size() << " plans dissolved imported partitions");
  CHECK(withDissolved > 0);
}
