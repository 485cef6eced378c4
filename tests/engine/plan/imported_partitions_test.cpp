// The file's subassemblies as the initial partition tree (issue 21, imported_partitions.h): named
// nested partitions, unities fused inside them (or across them, collapsing what splits a unity),
// a plan stuck on an imported partition planned with it dissolved (and undone with the edit that
// needed it), user fusions never dissolved, names in workspace files and in the plan's words.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/plan/imported_partitions.h"
#include "engine/plan/plan_json.h"
#include "engine/plan/plan_text.h"
#include "engine/plan/workspace.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

const Vec3 kUp(0, 0, 1), kDown(0, 0, -1);

// AS1's trap in four cubes: a bracket (p1) held by a bolt (p0) through a plate (p2), the nut
// (p3) under the plate. The file groups bolt, bracket and nut as "bracket-assembly": as one it
// is blocked by the plate both ways, and the plate by it. Apart, the nut drops, the bolt and
// then the bracket lift off.
HandScene bracketScene() {
  HandScene sc(4);
  sc.singular(0, kUp, {3});
  sc.singular(0, kDown, {1, 2});
  sc.singular(1, kUp, {0});
  sc.singular(1, kDown, {2});
  sc.singular(2, kUp, {0, 1});
  sc.singular(2, kDown, {0, 3});
  sc.singular(3, kUp, {0, 2});
  sc.singular(3, kDown, {});
  sc.as.subassemblies = {{"bracket-assembly", -1, {0, 1, 3}, {}}};
  return sc;
}


}  // namespace

TEST_CASE("imported partitions: the subassemblies are nested named partitions of the initial tree") {
  HandScene sc(5);
  sc.as.subassemblies = {{"outer", -1, {4}, {1}}, {"inner", 0, {0, 2}, {}}};
  const Planner p(sc.as, sc.info);
  const PartitionTree& t = p.tree();
  const int outer = t.findNamed("outer"), inner = t.findNamed("inner");
  REQUIRE(outer > 0);
  REQUIRE(inner > 0);
  CHECK(t.node(outer).parent == PartitionTree::kRoot);
  CHECK(t.node(inner).parent == outer);
  CHECK(t.node(outer).parts == std::vector<int>{0, 2, 4});
  CHECK(t.node(inner).parts == std::vector<int>{0, 2});
  CHECK(t.node(t.leafOf(1)).parent == PartitionTree::kRoot);
  CHECK(partitionName(t, sc.as, outer) == "outer");
  // Hostile structures are left out instead of breaking the tree: a part twice, a child index
  // out of order, a part out of range.
  PartitionTree bad(5);
  importSubassemblies(bad, {{"a", -1, {0, 1}, {}}, {"b", -1, {1, 2}, {}}, {"c", -1, {3, 99}, {}}, {"d", 1, {}, {0}}});
  CHECK(bad.findNamed("a") < 0);  // its part 1 was taken by b (imported first, innermost-first order)
  CHECK(bad.findNamed("b") > 0);
  CHECK(bad.findNamed("c") < 0);
  CHECK(bad.findNamed("d") < 0);
}

TEST_CASE("imported partitions: unities are fused inside the partition holding them, a split unity collapses the split") {
  HandScene sc(6);
  sc.as.subassemblies = {{"left", -1, {0, 1, 2}, {}}, {"right", -1, {3, 4}, {}}};
  sc.info.unities = {{0, 1}, {2, 3}};
  {
    const Planner p(sc.as, sc.info);
    const PartitionTree& t = p.tree();
    // {0, 1} fused inside "left"; {2, 3} straddles left and right: both collapse, fused under P0.
    CHECK(t.findNamed("left") < 0);
    CHECK(t.findNamed("right") < 0);
    const int u01 = t.node(t.leafOf(0)).parent, u23 = t.node(t.leafOf(2)).parent;
    CHECK(t.node(u01).parts == std::vector<int>{0, 1});
    CHECK(t.node(u23).parts == std::vector<int>{2, 3});
    CHECK(t.node(u23).parent == PartitionTree::kRoot);
  }
  sc.info.unities = {{0, 1}, {3, 4}};
  const Planner p(sc.as, sc.info);
  const PartitionTree& t = p.tree();
  const int left = t.findNamed("left"), right = t.findNamed("right");
  REQUIRE(left > 0);
  REQUIRE(right > 0);
  CHECK(t.node(t.node(t.leafOf(0)).parent).parent == left);  // the unity partition inside "left"
  CHECK(t.node(left).children.size() == 2);
  CHECK(t.node(right).children == std::vector<int>{t.leafOf(3), t.leafOf(4)});  // "right" is the unity
}

TEST_CASE("imported partitions: a plan stuck on one is planned with it dissolved, undone with the edit") {
  HandScene sc = bracketScene();
  Planner p(sc.as, sc.info);
  const int assembly = p.tree().findNamed("bracket-assembly");
  REQUIRE(assembly > 0);
  // As the file groups it the bracket can never come out.
  ProblemState asFiled = p.state();
  asFiled.tree.node(p.tree().leafOf(1)).required = true;
  CHECK_FALSE(p.planState(asFiled).solved);

  p.setRequired(p.tree().leafOf(1), true);
  const PlanResult& r = p.plan();
  CHECK(r.solved);
  REQUIRE(r.dissolved.size() == 1);
  CHECK(r.dissolved[0].name == "bracket-assembly");
  CHECK(r.dissolved[0].parts == std::vector<int>{0, 1, 3});
  CHECK(dissolvedSentence(r.dissolved[0]) == "bracket-assembly cannot come off as one: planned with its parts separately");
  CHECK_FALSE(p.tree().valid(assembly));
  CHECK(r.sequence.size() == 3);  // nut, bolt, bracket
  const nlohmann::json j = planJson(r, p.tree(), sc.as, sc.info.delta);
  REQUIRE(j["dissolved"].size() == 1);
  CHECK(j["dissolved"][0]["name"] == "bracket-assembly");
  // The next plan of the same state keeps saying it; planning the state now needs nothing more.
  CHECK(p.plan().dissolved.size() == 1);
  CHECK(p.planState(p.state()).solved);

  // One undo takes back the requirement and the dissolving; redo brings both.
  REQUIRE(p.undo());
  CHECK(p.tree().valid(assembly));
  CHECK_FALSE(p.tree().node(p.tree().leafOf(1)).required);
  CHECK(p.plan().dissolved.empty());
  REQUIRE(p.redo());
  CHECK_FALSE(p.tree().valid(assembly));
  CHECK(p.tree().node(p.tree().leafOf(1)).required);
  CHECK(p.plan().solved);
  CHECK_FALSE(p.canRedo());
}

TEST_CASE("imported partitions: the user's fusions are never dissolved, collapseImported is --flat-tree") {
  HandScene sc = bracketScene();
  Planner p(sc.as, sc.info);
  p.collapseImported();
  CHECK(p.tree().findNamed("bracket-assembly") < 0);
  CHECK(p.tree().node(PartitionTree::kRoot).children.size() == 4);
  const int fused = p.fuse({p.tree().leafOf(0), p.tree().leafOf(1), p.tree().leafOf(3)});
  p.setRequired(p.tree().leafOf(1), true);
  CHECK_FALSE(p.plan().solved);
  CHECK(p.plan().dissolved.empty());
  CHECK(p.tree().valid(fused));
  CHECK(!p.plan().problems.empty());
  // Undo of the flattening brings the imported partition back (one edit).
  p.undo();
  p.undo();
  p.undo();
  CHECK(p.tree().findNamed("bracket-assembly") > 0);
}

TEST_CASE("imported partitions: a free one leaves as one step, named in the plan's words and JSON") {
  HandScene sc(3);
  sc.singular(0, kUp, {});
  sc.singular(0, kDown, {1});
  sc.singular(1, kUp, {0});
  sc.singular(1, kDown, {});
  sc.singular(2, kUp, {});
  sc.as.subassemblies = {{"pair", -1, {0, 1}, {}}};
  Planner p(sc.as, sc.info);
  p.setRequired(p.tree().leafOf(1), true);
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  CHECK(r.dissolved.empty());
  REQUIRE(r.sequence.size() == 2);  // the pair up, then p1 down out of it
  const int pair = p.tree().findNamed("pair");
  CHECK(r.sequence[0].partition == pair);
  const nlohmann::json j = planJson(r, p.tree(), sc.as, sc.info.delta);
  CHECK(j["sequence"][0]["name"] == "pair");
  CHECK(partitionName(p.tree(), sc.as, pair) == "pair");
}

TEST_CASE("imported partitions: one the user marked required or gave an action is kept as it is") {
  HandScene sc = bracketScene();
  Planner p(sc.as, sc.info);
  const int assembly = p.tree().findNamed("bracket-assembly");
  p.setRequired(assembly, true);
  CHECK_FALSE(p.plan().solved);  // the whole subassembly cannot come out: the diagnosis says why
  CHECK(p.plan().dissolved.empty());
  CHECK(p.tree().valid(assembly));
  p.setRequired(assembly, false);
  p.designate(assembly, Designation{singularKey(kUp), std::nullopt, std::nullopt});
  p.setRequired(p.tree().leafOf(1), true);
  CHECK_FALSE(p.plan().solved);
  CHECK(p.plan().dissolved.empty());
  CHECK(p.tree().node(assembly).designated.has_value());
}

TEST_CASE("workspace: partition names round trip, a file from before names still opens") {
  HandScene sc = bracketScene();
  Planner p(sc.as, sc.info);
  p.setRequired(p.tree().leafOf(2), true);  // no plan made: the file's partition stays
  Workspace ws;
  ws.state = p.state();
  const std::string text = encodeWorkspace(ws);
  const Workspace back = decodeWorkspace(text, "w.json", p);
  CHECK(back.state == ws.state);
  CHECK(back.state.tree.findNamed("bracket-assembly") > 0);

  nlohmann::json old = nlohmann::json::parse(text);
  for (nlohmann::json& n : old["partitions"]) n.erase("name");
  const Workspace nameless = decodeWorkspace(old.dump(1), "old.json", p);
  CHECK(nameless.state.tree.findNamed("bracket-assembly") < 0);
  const int x = nameless.state.tree.node(nameless.state.tree.leafOf(0)).parent;
  CHECK(nameless.state.tree.node(x).parts == std::vector<int>{0, 1, 3});  // the structure is the file's
  CHECK(nameless.state.tree.node(x).name.empty());

  nlohmann::json hostile = nlohmann::json::parse(text);
  for (nlohmann::json& n : hostile["partitions"])
    if (n.contains("name")) n["name"] = 42;
  CHECK_THROWS_AS(decodeWorkspace(hostile.dump(), "bad.json", p), InputError);
  for (nlohmann::json& n : hostile["partitions"])
    if (n.contains("name")) n["name"] = std::string(5000, 'x');
  CHECK_THROWS_AS(decodeWorkspace(hostile.dump(), "bad.json", p), InputError);
}
