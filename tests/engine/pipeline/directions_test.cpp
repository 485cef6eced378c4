// Direction sets and prepared actions (SPEC §3.4, thesis §3.3.5.2–3).
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <set>

#include "engine/core/error.h"
#include "engine/preprocess/directions.h"
#include "engine/preprocess/stages.h"

using namespace dismantle;

namespace {

// Axis-aligned box centred at the origin with the given half extents (12 triangles).
Mesh box(const Vec3& half) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(), (i & 4 ? 1 : -1) * half.z());
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// A closed prism of `sides` sides around the z axis: a bolt shank.
Mesh prism(int sides, double radius, double halfLength) {
  Mesh m;
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * M_PI * k / sides;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -halfLength);
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), halfLength);
  }
  const auto bottom = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.emplace_back(0, 0, -halfLength);
  m.vertices.emplace_back(0, 0, halfLength);
  for (std::uint32_t k = 0; k < static_cast<std::uint32_t>(sides); ++k) {
    const std::uint32_t a = 2 * k, b = 2 * ((k + 1) % sides);
    m.triangles.push_back({a, b, a + 1});
    m.triangles.push_back({b, b + 1, a + 1});
    m.triangles.push_back({bottom, b, a});
    m.triangles.push_back({bottom + 1, a + 1, b + 1});
  }
  return m;
}

Assembly assemblyOf(std::vector<RawPart> raw) { return buildAssembly(std::move(raw), "test.obj", "memory"); }

Mat3 rotation(double angle, const Vec3& axis) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

bool parallel(const Vec3& a, const Vec3& b) { return a.dot(b) > 1 - 1e-12; }

// Every dual pair ⊥, no pair twice, and every part of a pair one of the part's directions.
void checkDualPairs(const PartActions& a) {
  std::set<std::pair<int, int>> seen;
  auto indexOf = [&](const Vec3& v) {
    for (std::size_t k = 0; k < a.directions.size(); ++k)
      if (a.directions[k] == v) return static_cast<int>(k);
    return -1;
  };
  for (const DualAction& d : a.dual) {
    CHECK(std::abs(d.primary.dot(d.secondary)) < 1e-9);
    const int p = indexOf(d.primary), s = indexOf(d.secondary);
    CHECK(p >= 0);
    CHECK(s >= 0);
    CHECK(seen.insert({p, s}).second);
  }
  for (std::size_t i = 0; i < a.directions.size(); ++i) {
    CHECK(std::abs(a.directions[i].norm() - 1) < 1e-12);
    for (std::size_t j = 0; j < i; ++j) CHECK_FALSE(parallel(a.directions[i], a.directions[j]));
  }
  REQUIRE(a.singular.size() == a.directions.size());
  for (std::size_t k = 0; k < a.singular.size(); ++k) CHECK(a.singular[k].dir == a.directions[k]);
}

PartActions actionsOf(const Assembly& as, int part, const PreprocessParams& params = {}) {
  StaticInfo info;
  prepareActions(as, params, info);
  return info.actions[part];
}

}  // namespace

TEST_CASE("an axis-aligned part gets the world axes only: 6 singular, 24 dual, in documented order") {
  Assembly as = assemblyOf({{"brick", box({1, 2, 3}), Mat3::Identity(), Vec3::Zero()}});
  PartActions a = actionsOf(as, 0);
  REQUIRE(a.directions.size() == 6);
  const Vec3 world[6] = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()};
  for (int k = 0; k < 6; ++k) CHECK(a.directions[k] == world[k]);  // exact, not approximately
  REQUIRE(a.dual.size() == 24);
  checkDualPairs(a);
  // p outer, s inner in direction order.
  CHECK(a.dual[0].primary == world[0]);
  CHECK(a.dual[0].secondary == world[2]);
  CHECK(a.dual[3].secondary == world[5]);
  CHECK(a.dual[4].primary == world[1]);
  CHECK(a.dual[23].primary == world[5]);
  CHECK(a.dual[23].secondary == world[3]);
}

TEST_CASE("a part placed with a rotation gets its file axes too: 12 singular, 48 dual") {
  const Mat3 R = rotation(0.5, {1, 2, 3});
  Assembly as = assemblyOf({{"brick", box({1, 2, 3}), R, Vec3(4, 5, 6)}});
  PartActions a = actionsOf(as, 0);
  REQUIRE(a.directions.size() == 12);
  REQUIRE(a.dual.size() == 48);
  checkDualPairs(a);
  for (int axis = 0; axis < 3; ++axis) {
    CHECK(parallel(a.directions[6 + 2 * axis], R.col(axis)));
    CHECK(parallel(a.directions[7 + 2 * axis], -R.col(axis)));
  }
  // The principal pairs come after the world pairs and use only principal axes.
  for (int k = 24; k < 48; ++k) {
    CHECK(std::abs(a.dual[k].primary.cwiseAbs().maxCoeff() - 1) > 1e-3);
    CHECK(std::abs(a.dual[k].secondary.cwiseAbs().maxCoeff() - 1) > 1e-3);
  }
}

TEST_CASE("principal axes that coincide with world axes are not repeated") {
  Mat3 quarterTurn = rotation(M_PI / 2, Vec3::UnitZ());  // columns ±y, ∓x, z up to rounding
  Assembly as = assemblyOf({{"brick", box({1, 2, 3}), quarterTurn, Vec3::Zero()}});
  REQUIRE(as.groups[0].axesFromFile);
  PartActions a = actionsOf(as, 0);
  CHECK(a.directions.size() == 6);
  CHECK(a.dual.size() == 24);
  checkDualPairs(a);
  // A turn about z alone shares the z axis: 6 world + 4 new, and 24 + 24 duals (z pairs differ).
  Assembly tilted = assemblyOf({{"brick", box({1, 2, 3}), rotation(0.3, Vec3::UnitZ()), Vec3::Zero()}});
  PartActions b = actionsOf(tilted, 0);
  CHECK(b.directions.size() == 10);
  CHECK(b.dual.size() == 48);
  checkDualPairs(b);
}

TEST_CASE("a bolt baked into world coordinates at an angle still gets its own axis (surface PCA)") {
  const Vec3 axis = Vec3(1, 2, 3).normalized();
  const Mat3 R = rotation(std::acos(Vec3::UnitZ().dot(axis)), Vec3::UnitZ().cross(axis));
  Mesh baked = prism(16, 0.5, 5).transformed(R, Vec3(10, -3, 2));  // vertices already in world frame
  Assembly as = assemblyOf({{"bolt", baked, Mat3::Identity(), Vec3::Zero()},
                            {"plate", box({3, 3, 0.2}), Mat3::Identity(), Vec3(0, 0, -4)}});
  REQUIRE_FALSE(as.groups[as.parts[0].group].axesFromFile);
  PartActions a = actionsOf(as, 0);
  checkDualPairs(a);
  bool alongAxis = false, againstAxis = false;
  for (const SingularAction& s : a.singular) {
    alongAxis = alongAxis || parallel(s.dir, axis);
    againstAxis = againstAxis || parallel(s.dir, -axis);
  }
  CHECK(alongAxis);
  CHECK(againstAxis);
  int dualsAlongAxis = 0;
  for (const DualAction& d : a.dual) dualsAlongAxis += parallel(d.primary, axis) || parallel(d.primary, -axis);
  CHECK(dualsAlongAxis == 8);  // ±axis as primary, each with the 4 perpendicular principal axes
  CHECK(a.dual.size() == 48);
  CHECK(actionsOf(as, 1).directions.size() == 6);  // the plate is axis-aligned
}

TEST_CASE("user directions are normalised, deduplicated and paired with every perpendicular direction") {
  Assembly as = assemblyOf({{"brick", box({1, 2, 3}), Mat3::Identity(), Vec3::Zero()}});
  PreprocessParams params;
  params.extraDirections = {Vec3(1, 1, 0), Vec3(0, 0, 2), Vec3(3, -3, 0)};  // (0,0,2) is +z again
  PartActions a = actionsOf(as, 0, params);
  REQUIRE(a.directions.size() == 8);
  CHECK(parallel(a.directions[6], Vec3(1, 1, 0).normalized()));
  CHECK(parallel(a.directions[7], Vec3(1, -1, 0).normalized()));
  // u1 with ±z and u2 (6), u2 with ±z (4; u1–u2 already there): 24 + 10.
  CHECK(a.dual.size() == 34);
  checkDualPairs(a);
  CHECK(a.dual[24].primary == a.directions[6]);
  CHECK(a.dual[24].secondary == a.directions[4]);
  CHECK(a.dual[25].primary == a.directions[4]);
  CHECK(a.dual[25].secondary == a.directions[6]);
}

TEST_CASE("fixed parts and separators get no actions, unknown names are a clear error") {
  Assembly as = assemblyOf({{"base", box({5, 5, 1}), Mat3::Identity(), Vec3::Zero()},
                            {"wall", box({1, 5, 5}), Mat3::Identity(), Vec3(6, 0, 0)},
                            {"lid", box({1, 1, 1}), Mat3::Identity(), Vec3(0, 0, 3)}});
  as.parts[2].fixed = true;  // flagged in the model (e.g. by the workbench)
  PreprocessParams params;
  params.fixed = {"base"};
  params.separators = {"wall"};
  StaticInfo info;
  prepareActions(as, params, info);
  CHECK(info.fixed == std::vector<bool>{true, true, true});
  CHECK(info.separator == std::vector<bool>{false, true, false});
  for (const PartActions& a : info.actions) {
    CHECK(a.directions.empty());
    CHECK(a.singular.empty());
    CHECK(a.dual.empty());
  }
  params.fixed = {"base", "nosuch"};
  CHECK_THROWS_WITH_AS(prepareActions(as, params, info), doctest::Contains("test.obj: no part named 'nosuch' (given to --fixed)"),
                       InputError);
  params.fixed.clear();
  params.separators = {"wal"};
  CHECK_THROWS_WITH_AS(resolveFixedParts(as, params), doctest::Contains("--separator"), InputError);
}

TEST_CASE("members of one group share the direction set, different groups get their own") {
  const Mat3 R = rotation(0.7, {0, 1, 1});
  Assembly as = assemblyOf({{"a", box({1, 2, 3}), R, Vec3::Zero()},
                            {"b", box({1, 2, 3}), R, Vec3(10, 0, 0)},
                            {"c", box({1, 2, 3}), Mat3::Identity(), Vec3(20, 0, 0)}});
  StaticInfo info;
  prepareActions(as, {}, info);
  REQUIRE(as.parts[0].group == as.parts[1].group);
  CHECK(info.actions[0].directions == info.actions[1].directions);
  CHECK(info.actions[0].directions.size() == 12);
  CHECK(info.actions[2].directions.size() == 6);
}

TEST_CASE("a cube's principal axes (isotropic surface) stay the world axes") {
  Assembly as = assemblyOf({{"cube", box({1, 1, 1}), Mat3::Identity(), Vec3::Zero()}});
  CHECK(actionsOf(as, 0).directions.size() == 6);
}
