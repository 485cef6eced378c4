// Known answers on small hand-made scenes (gaps of 0.05 stand in for shrinking): a lid in a crate,
// a bolt through two plates with a nut, a part that needs a dual motion, a grid of blocks, and
// unities (a part sealed in a hollow box).
#include <doctest/doctest.h>

#include <algorithm>
#include <set>

#include "engine/preprocess/cspace/blocking.h"
#include "engine/preprocess/stages.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

constexpr double g = 0.05;

RawPart part(const std::string& name, Mesh m) {
  RawPart p;
  p.name = name;
  p.mesh = std::move(m);
  return p;
}
RawPart boxPart(const std::string& name, Vec3 lo, Vec3 hi) { return part(name, boxMesh(lo, hi)); }

int axisIndex(const PartActions& a, const Vec3& d) {
  for (std::size_t k = 0; k < a.singular.size(); ++k)
    if ((a.singular[k].dir - d).norm() < 1e-12) return static_cast<int>(k);
  return -1;
}

// Parts blocking S(d) of part p in every sample (full mask), and the union of all blockers.
std::set<int> fullBlockers(const StaticInfo& info, int p, const Vec3& d) {
  std::set<int> out;
  const int k = axisIndex(info.actions[p], d);
  REQUIRE(k >= 0);
  for (const SingularBlocker& b : info.actions[p].singular[k].blockers)
    if (b.mask == fullMask(info.params.res)) out.insert(b.part);
  return out;
}
std::set<int> anyBlockers(const StaticInfo& info, int p, const Vec3& d) {
  std::set<int> out;
  const int k = axisIndex(info.actions[p], d);
  REQUIRE(k >= 0);
  for (const SingularBlocker& b : info.actions[p].singular[k].blockers) out.insert(b.part);
  return out;
}

// Is some sample of S(d) clear of all parts (SPEC §3.6)?
bool singularFree(const StaticInfo& info, int p, const Vec3& d) {
  const int k = axisIndex(info.actions[p], d);
  SampleMask all = 0;
  for (const SingularBlocker& b : info.actions[p].singular[k].blockers) all |= b.mask;
  return all != fullMask(info.params.res);
}

// Is D(pr, se) free with all parts present (SPEC §3.7)?
bool dualFree(const StaticInfo& info, int p, const Vec3& pr, const Vec3& se) {
  for (const DualAction& d : info.actions[p].dual) {
    if ((d.primary - pr).norm() > 1e-12 || (d.secondary - se).norm() > 1e-12) continue;
    int limit = info.params.stops;
    for (const PrimaryBlocker& b : d.primaryBlockers) limit = std::min(limit, b.firstBlockedStop);
    std::vector<bool> blocked(info.params.stops, false);
    for (const SecondaryBlocker& b : d.secondaryBlockers)
      for (const StopRange& r : b.stops)
        for (int q = r.first; q <= r.last; ++q) blocked[q] = true;
    for (int q = 0; q < limit; ++q)
      if (!blocked[q]) return true;
    return false;
  }
  FAIL("no such dual action");
  return false;
}

PreparedScene run(const SceneSpec& spec) {
  PreparedScene ps = prepareScene(spec, 5, 2.0, 255);
  NullTaskContext ctx;
  computeBlockingCpu(ps.as, ps.info, ctx);
  return ps;
}

const Vec3 X = Vec3::UnitX(), Y = Vec3::UnitY(), Z = Vec3::UnitZ();
const std::vector<Vec3> kSideways = {X, -X, Y, -Y};
const std::vector<Vec3> kAxes = {X, -X, Y, -Y, Z, -Z};

}  // namespace

TEST_CASE("a lid in a crate is free only upwards") {
  SceneSpec s;
  s.parts = {boxPart("bottom", {0, 0, 0}, {4, 4, 0.5}),
             boxPart("wall-x0", {0, 0, 0.5 + g}, {0.5, 4, 3}),
             boxPart("wall-x1", {3.5, 0, 0.5 + g}, {4, 4, 3}),
             boxPart("wall-y0", {0.5 + g, 0, 0.5 + g}, {3.5 - g, 0.5, 3}),
             boxPart("wall-y1", {0.5 + g, 3.5, 0.5 + g}, {3.5 - g, 4, 3}),
             boxPart("lid", {0.5 + g, 0.5 + g, 0.5 + g}, {3.5 - g, 3.5 - g, 1.0})};
  s.fixed = {true, true, true, true, true, false};
  const PreparedScene ps = run(s);
  const StaticInfo& info = ps.info;
  const int lid = 5;
  CHECK(singularFree(info, lid, Z));
  CHECK(anyBlockers(info, lid, Z).empty());
  CHECK(fullBlockers(info, lid, -Z) == std::set<int>{0});
  CHECK(fullBlockers(info, lid, X) == std::set<int>{2});
  CHECK(fullBlockers(info, lid, -X) == std::set<int>{1});
  CHECK(fullBlockers(info, lid, Y) == std::set<int>{4});
  CHECK(fullBlockers(info, lid, -Y) == std::set<int>{3});
  for (const Vec3& d : {Vec3(X), Vec3(-X), Vec3(Y), Vec3(-Y), Vec3(-Z)}) CHECK_FALSE(singularFree(info, lid, d));
  // up first, then sideways: free; sideways first then sideways: the walls block every stop
  CHECK(dualFree(info, lid, Z, X));
  CHECK_FALSE(dualFree(info, lid, X, Y));
  CHECK_FALSE(dualFree(info, lid, -Y, X));
  CHECK(findUnities(info).empty());
}

TEST_CASE("a bolt through two plates with a nut") {
  SceneSpec s;
  const double hole = 0.3, shank = 0.25;
  s.parts = {part("plate1", squareFrameMesh(2.0, hole, 0, 0.5)),
             part("plate2", squareFrameMesh(2.0, hole, 0.5 + g, 1.0)),
             part("bolt", tPrismMesh(shank, -0.8, 1.0 + g, 0.6, 0.3)),
             part("nut", squareFrameMesh(0.5, 0.27, -0.6, -g))};
  s.fixed = {false, false, false, false};
  const PreparedScene ps = run(s);
  const StaticInfo& info = ps.info;
  const int plate1 = 0, plate2 = 1, bolt = 2, nut = 3;
  // the bolt only leaves upwards (the head sits on plate2, the shank fills the holes)
  CHECK(singularFree(info, bolt, Z));
  // (rays run to infinity: every part under the head blocks the bolt going down)
  CHECK(fullBlockers(info, bolt, -Z) == std::set<int>{plate1, plate2, nut});
  CHECK(fullBlockers(info, bolt, X) == std::set<int>{plate1, plate2, nut});
  // the nut slides off the end of the shank, and only that way
  CHECK(singularFree(info, nut, -Z));
  CHECK(fullBlockers(info, nut, Z) == std::set<int>{plate1, plate2, bolt});
  CHECK(fullBlockers(info, nut, Y) == std::set<int>{bolt});
  // the plates are held by the shank sideways and by the head / nut along z
  CHECK(fullBlockers(info, plate2, Z) == std::set<int>{bolt});
  CHECK(fullBlockers(info, plate2, -Z) == std::set<int>{plate1, nut});
  CHECK(fullBlockers(info, plate2, X) == std::set<int>{bolt});
  CHECK(fullBlockers(info, plate1, -Z) == std::set<int>{nut});
  CHECK(fullBlockers(info, plate1, Z) == std::set<int>{plate2, bolt});
  for (const Vec3& d : kAxes) {
    CHECK_FALSE(singularFree(info, plate1, d));
    CHECK_FALSE(singularFree(info, plate2, d));
  }
  // pairwise, plate2 and the bolt are not a unity: the bolt leaves plate2 upwards
  CHECK(findUnities(info).empty());
}

TEST_CASE("a part under a ceiling in a channel needs a dual motion") {
  SceneSpec s;
  s.parts = {boxPart("floor", {-1, -1, -1}, {5, 1, 0}),
             boxPart("piece", {0, -0.5, g}, {1, 0.5, 1}),
             boxPart("ceiling", {-0.5, -1, 1 + g}, {2, 1, 1.5}),
             boxPart("back", {-0.5, -1, g}, {-g, 1, 1}),
             boxPart("far", {4, -1, g}, {4.5, 1, 2}),
             boxPart("side0", {-0.5, -1, g}, {4, -0.5 - g, 1}),
             boxPart("side1", {-0.5, 0.5 + g, g}, {4, 1, 1})};
  s.fixed = {true, false, true, true, true, true, true};
  const PreparedScene ps = run(s);
  const StaticInfo& info = ps.info;
  const int piece = 1;
  for (const Vec3& d : kAxes) CHECK_FALSE(singularFree(info, piece, d));
  CHECK(fullBlockers(info, piece, X) == std::set<int>{4});
  CHECK(fullBlockers(info, piece, Z) == std::set<int>{2});
  CHECK(dualFree(info, piece, X, Z));
  CHECK_FALSE(dualFree(info, piece, -X, Z));
  CHECK_FALSE(dualFree(info, piece, Z, X));
  // the primary blocker of D(+x, ·) is the far wall, 3 away: f = ⌈3/Δ⌉
  for (const DualAction& d : info.actions[piece].dual) {
    if ((d.primary - X).norm() > 0) continue;
    REQUIRE(d.primaryBlockers.size() == 1);
    CHECK(d.primaryBlockers[0].part == 4);
    CHECK(d.primaryBlockers[0].firstBlockedStop == static_cast<int>(std::ceil(3.0 / info.delta)));
  }
}

TEST_CASE("a grid of blocks on a fixed floor") {
  SceneSpec s;
  s.parts.push_back(boxPart("floor", {-1, -1, -1}, {4, 4, -g}));
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      s.parts.push_back(boxPart("b" + std::to_string(i) + std::to_string(j), Vec3(i, j, 0),
                                Vec3(i + 1 - g, j + 1 - g, 1)));
  s.fixed.assign(s.parts.size(), false);
  s.fixed[0] = true;
  const PreparedScene ps = run(s);
  const StaticInfo& info = ps.info;
  auto id = [](int i, int j) { return 1 + j * 3 + i; };
  const int c = id(1, 1);
  CHECK(fullBlockers(info, c, X) == std::set<int>{id(2, 1)});
  CHECK(anyBlockers(info, c, X) == std::set<int>{id(2, 1)});
  CHECK(fullBlockers(info, c, -X) == std::set<int>{id(0, 1)});
  CHECK(fullBlockers(info, c, Y) == std::set<int>{id(1, 2)});
  CHECK(fullBlockers(info, c, -Z) == std::set<int>{0});
  CHECK(anyBlockers(info, c, Z).empty());
  CHECK(singularFree(info, id(0, 0), -X));
  // a ray runs to infinity: every block of the row ahead blocks
  CHECK(fullBlockers(info, id(0, 0), X) == std::set<int>{id(1, 0), id(2, 0)});
  CHECK(dualFree(info, c, Z, X));
  // all blocks share one group: the C-space of the group with itself served all pairs
  CHECK(ps.as.groups.size() == 2);
  CHECK(findUnities(info).empty());
}

TEST_CASE("a part sealed in a hollow box forms a unity with it") {
  SceneSpec s;
  s.parts = {part("shell", hollowBoxMesh({0, 0, 0}, {3, 3, 3}, {0.5, 0.5, 0.5}, {2.5, 2.5, 2.5})),
             boxPart("inside", {0.5 + g, 0.5 + g, 0.5 + g}, {2.5 - g, 2.5 - g, 2.5 - g}),
             boxPart("outside", {4, 0, 0}, {5, 1, 1}),
             boxPart("stuck-on-fixed", {-3, 0, 0}, {-2, 1, 1}),
             part("fixed-cage", hollowBoxMesh({-3.5, -0.5, -0.5}, {-1.5, 1.5, 1.5}, {-3 - g, -g, -g}, {-2 + g, 1 + g, 1 + g}))};
  s.fixed = {false, false, false, false, true};
  const PreparedScene ps = run(s);
  for (const Vec3& d : kAxes) {
    CHECK(fullBlockers(ps.info, 1, d).count(0) == 1);
    CHECK(fullBlockers(ps.info, 0, d).count(1) == 1);
  }
  const auto u = findUnities(ps.info);
  CHECK(u == std::vector<std::pair<int, int>>{{0, 1}, {3, 4}});
}
