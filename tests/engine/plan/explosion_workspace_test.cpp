// Explosion layout (§4.2.4.1) invariants, the workspace file round trip and its bad-file errors,
// and the action text syntax.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "engine/plan/action_syntax.h"
#include "engine/plan/planner.h"
#include "engine/plan/workspace.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

bool strictlyOverlap(const Aabb& a, const Aabb& b) {
  return (a.lo.array() < b.hi.array()).all() && (b.lo.array() < a.hi.array()).all();
}

}  // namespace

TEST_CASE("explosion: each partition moves along its path, clear of the growing box and its layer") {
  std::mt19937 rng(4);
  int laidOut = 0;
  for (int it = 0; it < 30; ++it) {
    SyntheticScene s = randomSynthetic(12 + static_cast<int>(rng() % 20), rng, 1);
    Planner p(s.as, s.info);
    for (int k = 0; k < 3; ++k) {
      const int x = p.tree().leafOf(static_cast<int>(rng() % s.as.parts.size()));
      if (p.tree().node(x).parent == 0) p.setRequired(x, true);
    }
    const PlanResult& r = p.plan();
    if (!r.solved) continue;
    ++laidOut;
    const ExplosionParams params{0.05};
    const ExplosionLayout lay = p.explosion(params);
    const double gap = params.spacing * s.as.diameter;
    Aabb bb = s.as.bbox;
    for (const auto& layer : r.layers) {
      std::vector<Aabb> placed;
      for (int x : layer) {
        Aabb box;
        for (int q : p.tree().node(x).parts) box.extend(p.index().partBox(q));
        const Vec3 off = lay.partitionOffset.at(x);
        const Aabb moved = box.translated(off);
        CHECK_FALSE(strictlyOverlap(moved, Aabb{bb.lo - Vec3::Constant(gap * 0.999), bb.hi + Vec3::Constant(gap * 0.999)}));
        for (const Aabb& o : placed) CHECK_FALSE(strictlyOverlap(moved, o));
        // Along the path: the offset minus the finite legs is parallel to the last leg, forward.
        const SequenceStep* st = nullptr;
        for (const auto& q : r.sequence)
          if (q.partition == x) st = &q;
        REQUIRE(st);
        const auto path = st->action.path(s.info.delta);
        Vec3 rest = off;
        for (std::size_t k = 0; k + 1 < path.size(); ++k) rest -= path[k];
        CHECK(rest.cross(path.back()).norm() <= 1e-9 * (1 + rest.norm()));
        CHECK(rest.dot(path.back()) >= 0);
        placed.push_back(moved);
      }
      for (const Aabb& o : placed) bb.extend(o);
    }
  }
  CHECK(laidOut > 5);
}

// Laying a parent out with its parts' original boxes (ignoring where its exploded children are
// displayed) let a child stick out of its parent's placed box; this found one such overlap in
// these 1,800 nested layouts before the layout used displayed boxes.
TEST_CASE("explosion of nested partitions: displayed boxes of different partitions never overlap") {
  std::mt19937 rng(12);
  int nestedLayouts = 0, deepLayouts = 0;
  for (int it = 0; it < 3000; ++it) {
    NestedProblem np(rng, 2);
    const SyntheticScene& s = np.s;
    Planner& p = np.p;
    const PlanResult& r = p.plan();
    if (!r.solved) continue;
    bool nested = false, deep = false;
    for (const SequenceStep& st : r.sequence) {
      const int parent = p.tree().node(st.partition).parent;
      nested = nested || parent != PartitionTree::kRoot;
      deep = deep || (parent != PartitionTree::kRoot && p.tree().node(parent).parent != PartitionTree::kRoot);
    }
    if (!nested) continue;
    ++nestedLayouts;
    deepLayouts += deep;
    ExplosionParams params{0.03};
    if (it % 2) params.view = obliqueView();  // screen separation lengthens paths, keeps these invariants
    const ExplosionLayout lay = p.explosion(params);
    const int n = static_cast<int>(s.as.parts.size());
    // Each part's offset is the sum of the offsets of the sequence partitions holding it; its
    // deepest such partition (or −1) says which parts move as one.
    std::vector<int> deepest(n, -1);
    std::vector<Vec3> sum(n, Vec3::Zero());
    for (const SequenceStep& st : r.sequence)
      for (int q : p.tree().node(st.partition).parts) {
        sum[q] += lay.partitionOffset.at(st.partition);
        if (deepest[q] < 0 || p.tree().depth(st.partition) > p.tree().depth(deepest[q])) deepest[q] = st.partition;
      }
    for (int q = 0; q < n; ++q) CHECK((lay.partOffset[q] - sum[q]).norm() <= 1e-9 * (1 + sum[q].norm()));
    // Parts that move differently are apart where they are displayed.
    for (int q = 0; q < n; ++q)
      for (int o = q + 1; o < n; ++o) {
        if (deepest[q] == deepest[o]) continue;
        const Aabb a = p.index().partBox(q).translated(lay.partOffset[q]);
        const Aabb b = p.index().partBox(o).translated(lay.partOffset[o]);
        CHECK_MESSAGE(!strictlyOverlap(a, b), "parts " << q << " and " << o << " overlap in the explosion (it " << it << ")");
      }
    // Each partition's own offset runs along its removal path (finite legs, then the last leg).
    for (const SequenceStep& st : r.sequence) {
      const auto path = st.action.path(s.info.delta);
      Vec3 rest = lay.partitionOffset.at(st.partition);
      for (std::size_t k = 0; k + 1 < path.size(); ++k) rest -= path[k];
      CHECK(rest.cross(path.back()).norm() <= 1e-9 * (1 + rest.norm()));
      CHECK(rest.dot(path.back()) >= 0);
    }
  }
  MESSAGE(nestedLayouts << " layouts with nested partitions, " << deepLayouts << " nested two deep");
  CHECK(nestedLayouts >= 1000);
  CHECK(deepLayouts >= 100);
}

TEST_CASE("workspace: save and load restore the whole problem, bad files get clear errors") {
  std::mt19937 rng(8);
  SyntheticScene s = randomSynthetic(12, rng, 1);
  s.info.unities.clear();
  Planner p(s.as, s.info);
  p.setRequired(3, true);
  const int f = p.fuse({5, 6});
  p.setRequired(f, true);
  const auto keys = p.actionsOf(4);
  REQUIRE_FALSE(keys.empty());
  p.designate(4, Designation{keys.front(), keys.front().type == ActionType::Singular ? std::optional<int>(1) : std::nullopt,
                             keys.front().type == ActionType::Dual ? std::optional<int>(2) : std::nullopt});
  p.setExtendedMotion(7, {Vec3(0, 0, 0.5), Vec3(1, 0, 0)}, {2, 9});
  p.setPlannerFixed(10, true);
  const std::string dir = std::filesystem::temp_directory_path() / ("plan_ws_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/w.json";
  Workspace ws;
  ws.modelFile = "model.obj";
  ws.staticInfoFile = "model.dstat";
  ws.state = p.state();
  ws.viewJson = R"({"camera":[1,2,3]})";
  saveWorkspace(file, ws);
  const Workspace back = loadWorkspace(file, p);
  CHECK(back.state == p.state());
  CHECK(back.modelFile == "model.obj");
  CHECK(back.viewJson == R"({"camera":[1,2,3]})");
  Planner q(s.as, s.info);
  q.setState(back.state);
  CHECK(q.plan() == p.plan());

  auto write = [&](const std::string& text) {
    std::ofstream(file, std::ios::trunc) << text;
  };
  auto refuses = [&](const std::string& text, const std::string& fragment) {
    write(text);
    try {
      loadWorkspace(file, p);
      FAIL("accepted a bad workspace: " << fragment);
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find(file) != std::string::npos);
      CHECK_MESSAGE(std::string(e.what()).find(fragment) != std::string::npos, e.what());
    }
  };
  const std::string good = encodeWorkspace(ws);
  refuses("", "bad workspace");
  refuses("{\"format\":\"x\"}", "not a dismantle workspace");
  refuses(good.substr(0, good.size() / 2), "bad workspace");
  std::string wrongCount = good;
  wrongCount.replace(wrongCount.find("\"part_count\": 12"), 16, "\"part_count\": 13");
  refuses(wrongCount, "parts");
  std::string cycle = good;
  const auto at = cycle.find("\"parent\": 0");
  REQUIRE(at != std::string::npos);
  cycle.replace(at, 11, "\"parent\": 1");
  refuses(cycle, "partition");
  CHECK_THROWS_AS(loadWorkspace(dir + "/missing.json", p), InputError);
  std::filesystem::remove_all(dir);
}

TEST_CASE("action text: S, D and E forms with samples and stops") {
  ActionText a = parseActionText("S(+z)");
  CHECK(a.type == ActionType::Singular);
  CHECK(a.vectors[0] == Vec3(0, 0, 1));
  a = parseActionText("S(0, 0.5, 1)#7");
  CHECK(a.vectors[0] == Vec3(0, 0.5, 1));
  CHECK(a.sample == 7);
  a = parseActionText("D(+x,-z)@12");
  CHECK(a.type == ActionType::Dual);
  CHECK(a.vectors[1] == Vec3(0, 0, -1));
  CHECK(a.stop == 12);
  a = parseActionText("E(0,0,2,1,0,0)");
  CHECK(a.type == ActionType::Extended);
  CHECK(a.vectors.size() == 2);
  for (const char* bad : {"", "X(+z)", "S+z", "S(+w)", "S(1,2)", "D(+x)", "S(+z)@3", "D(+x,+z)#1", "S(0,0,0)", "S(+z)#a"})
    CHECK_THROWS_AS(parseActionText(bad), Error);
}
