// Known answers of issue 4 on geometric scenes whose static information is computed by sweeping
// (scene_util.h); every plan is replayed with the exact sweep.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "engine/plan/planner.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

BoxSpec B(double x0, double y0, double z0, double x1, double y1, double z1) { return {Vec3(x0, y0, z0), Vec3(x1, y1, z1)}; }

struct Fixture {
  Assembly as;
  StaticInfo info;
  explicit Fixture(const std::vector<PartSpec>& parts, int stops = 32) : as(buildScene(parts)), info(sweepStaticInfo(as, 3, stops)) {}
};

std::vector<std::string> sequenceNames(const Planner& p, const PlanResult& r) {
  std::vector<std::string> out;
  for (const SequenceStep& s : r.sequence) {
    std::string n;
    for (int q : p.tree().node(s.partition).parts) n += (n.empty() ? "" : "+") + p.assembly().parts[q].name;
    out.push_back(n);
  }
  return out;
}

// A crate (fixed body) with a lid, an item inside and two loose parts outside.
std::vector<PartSpec> crate() {
  return {{"body",
           {B(0, 0, 0, 6, 6, 1), B(0, 0, 1, 1, 6, 4), B(5, 0, 1, 6, 6, 4), B(1, 0, 1, 5, 1, 4), B(1, 5, 1, 5, 6, 4)},
           true},
          {"lid", {B(-0.2, -0.2, 4.1, 6.2, 6.2, 4.5)}},
          {"item", {B(2, 2, 1.1, 4, 4, 3)}},
          {"loose1", {B(8, 0, 0, 9, 1, 1)}},
          {"loose2", {B(-3, 0, 0, -2, 1, 1)}}};
}

}  // namespace

TEST_CASE("crate: the lid comes off first, then the item, loose parts are pruned") {
  Fixture f(crate());
  Planner p(f.as, f.info);
  p.setRequired(partitionOf(p, "item"), true);
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  CHECK(sequenceNames(p, r) == std::vector<std::string>{"lid", "item"});
  CHECK(r.sequence[0].action.type == ActionType::Singular);
  CHECK(r.sequence[0].action.dir.isApprox(Vec3::UnitZ()));
  CHECK(r.sequence[1].action.dir.isApprox(Vec3::UnitZ()));
  CHECK(r.sequence[0].phase < r.sequence[1].phase);
  CHECK(r.layers.size() == 2);
  CHECK(r.peeledCount() > r.sequence.size());  // the loose parts were peeled, then pruned
  CHECK(replayCollision(p, r).empty());
}

TEST_CASE("plates: the T-slot bolt needs a dual motion, after nut and top plate") {
  std::vector<PartSpec> parts = {
      {"base",
       {B(0, 0, 0, 10, 4, 0.4), B(0, 0, 0.4, 10, 1, 1), B(0, 3, 0.4, 10, 4, 1), B(0, 1, 0.4, 1, 3, 1), B(9, 1, 0.4, 10, 3, 1),
        B(1, 1, 0.8, 7, 1.7, 1), B(1, 2.3, 0.8, 7, 3, 1)},
       true},
      {"bolt", {B(2.1, 1.1, 0.45, 2.9, 2.9, 0.75), B(2.35, 1.85, 0.75, 2.65, 2.15, 2.0)}},
      {"plate",
       {B(1, 0.5, 1.05, 6, 1.75, 1.5), B(1, 2.25, 1.05, 6, 3.5, 1.5), B(1, 1.75, 1.05, 2.25, 2.25, 1.5),
        B(2.75, 1.75, 1.05, 6, 2.25, 1.5)}},
      {"nut",
       {B(2.2, 1.7, 1.55, 2.8, 1.8, 1.8), B(2.2, 2.2, 1.55, 2.8, 2.3, 1.8), B(2.2, 1.8, 1.55, 2.3, 2.2, 1.8),
        B(2.7, 1.8, 1.55, 2.8, 2.2, 1.8)}}};
  Fixture f(parts);
  Planner p(f.as, f.info);
  p.setRequired(partitionOf(p, "bolt"), true);
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  CHECK(sequenceNames(p, r) == std::vector<std::string>{"nut", "plate", "bolt"});
  const ChosenAction& a = r.sequence.back().action;
  CHECK(a.type == ActionType::Dual);
  CHECK(a.primary.isApprox(Vec3::UnitX()));
  CHECK(a.secondary.isApprox(Vec3::UnitZ()));
  const double shift = a.stop * f.info.delta;
  CHECK(shift >= 4.9);
  CHECK(shift <= 6.1);
  CHECK(replayCollision(p, r).empty());
}

namespace {

// Fig. 3.5: two interlocked parts in a fixed open box; only together can they leave.
std::vector<PartSpec> fig35() {
  return {{"A", {B(0, -1, 0, 6, 3, 1), B(0, -1, 1, 1, 3, 6), B(5, -1, 1, 6, 3, 6), B(1, -1, 1, 5, 0, 6), B(1, 2, 1, 5, 3, 6)}, true},
          {"B", {B(1.1, 0.1, 1.1, 2, 1.9, 4), B(2, 0.1, 3.5, 4.4, 1.9, 4), B(2, 0.1, 1.1, 4.4, 1.9, 1.6)}},
          {"C", {B(4.5, 0.1, 1.1, 4.9, 1.9, 4), B(2.1, 0.1, 2, 4.5, 1.9, 3)}}};
}

bool hasProblem(const PlanResult& r, int partition, const std::string& reason, int blocker) {
  for (const Problem& pr : r.problems)
    if (pr.partition == partition && pr.reason == reason && std::count(pr.blockers.begin(), pr.blockers.end(), blocker)) return true;
  return false;
}

}  // namespace

TEST_CASE("Fig. 3.5: fails naively, diagnosis names the stuck pair, fusing solves") {
  Fixture f(fig35());
  CHECK(f.info.unities.empty());
  Planner p(f.as, f.info);
  const int b = partitionOf(p, "B"), c = partitionOf(p, "C");
  p.setRequired(b, true);
  {
    const PlanResult& r = p.plan();
    CHECK_FALSE(r.solved);
    CHECK(hasProblem(r, b, "stuck", c));
    CHECK(hasProblem(r, c, "problem", b));
    CHECK(r.sequence.empty());
  }
  const int bc = p.fuse({b, c});
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  REQUIRE(r.sequence.size() == 2);
  CHECK(r.sequence[0].partition == bc);
  CHECK(r.sequence[0].action.dir.isApprox(Vec3::UnitZ()));
  CHECK(r.sequence[1].partition == b);
  CHECK(r.sequence[1].dependencies == std::vector<int>{bc});
  CHECK(replayCollision(p, r).empty());
  // Undo brings the failure back.
  REQUIRE(p.undo());
  CHECK_FALSE(p.plan().solved);
}

namespace {

// Fig. 3.6: E required; D (heavy) above it; A right of it, held by C; a fixed frame with walls,
// a roof over A and C, and a post left of E; B is a loose distractor.
std::vector<PartSpec> fig36() {
  return {{"frame",
           {B(-5, -1, -1, 5, 2, 0), B(-5, -0.6, 0, 5, -0.1, 3), B(-5, 1.1, 0, 5, 1.6, 3), B(0.6, 0, 1.7, 3, 1, 2),
            B(-1.5, 0, 0, -0.6, 1, 2)},
           true},
          {"A", {B(0.6, 0, 0.1, 1.5, 1, 1)}},
          {"B", {B(3.5, 0, 0.1, 4.5, 1, 0.5)}},
          {"C", {B(1.6, 0, 0.1, 2.5, 1, 1)}},
          {"D", {B(-0.5, 0, 1.1, 0.5, 1, 1.6)}},
          {"E", {B(-0.5, 0, 0.1, 0.5, 1, 1)}}};
}

}  // namespace

TEST_CASE("Fig. 3.6: designating the required part's direction changes the path") {
  Fixture f(fig36());
  Planner p(f.as, f.info);
  const int e = partitionOf(p, "E");
  p.setRequired(e, true);
  const PlanResult r1 = p.plan();
  REQUIRE(r1.solved);
  CHECK(sequenceNames(p, r1) == std::vector<std::string>{"D", "E"});
  CHECK(r1.peeledCount() > r1.sequence.size());
  CHECK(replayCollision(p, r1).empty());
  const auto key = p.findAction(e, ActionType::Singular, {Vec3::UnitX()});
  REQUIRE(key);
  p.designate(e, Designation{*key, std::nullopt, std::nullopt});
  const PlanResult r2 = p.plan();
  REQUIRE(r2.solved);
  // B lies on the +x ray of A and E, C holds A: all three go, D stays.
  CHECK(sequenceNames(p, r2) == std::vector<std::string>{"B", "C", "A", "E"});
  CHECK(r2.sequence.back().action.dir.isApprox(Vec3::UnitX()));
  CHECK(replayCollision(p, r2).empty());
}

TEST_CASE("mecanum-like wheel: 32 removals in 4 phases, similar parts adjacent") {
  std::vector<PartSpec> parts;
  PartSpec housing{"housing", {B(-7, -7, -1, 7, 7, 0)}, true};
  const double thick[4] = {0.3, 0.4, 0.35, 0.25};
  const char* names[4] = {"disc", "rod", "roller", "pin"};
  std::vector<PartSpec> pieces;
  for (int k = 0; k < 8; ++k) {
    const double a = k * 3.14159265358979 / 4;
    const double cx = std::round(5 * std::cos(a) * 10) / 10, cy = std::round(5 * std::sin(a) * 10) / 10;
    housing.boxes.push_back(B(cx - 0.8, cy - 0.8, 0, cx - 0.6, cy + 0.8, 2.2));
    housing.boxes.push_back(B(cx + 0.6, cy - 0.8, 0, cx + 0.8, cy + 0.8, 2.2));
    housing.boxes.push_back(B(cx - 0.6, cy - 0.8, 0, cx + 0.6, cy - 0.6, 2.2));
    housing.boxes.push_back(B(cx - 0.6, cy + 0.6, 0, cx + 0.6, cy + 0.8, 2.2));
    double z = 0.1;
    for (int l = 0; l < 4; ++l) {
      pieces.push_back({std::string(names[l]) + std::to_string(k), {B(cx - 0.5, cy - 0.5, z, cx + 0.5, cy + 0.5, z + thick[l])}});
      z += thick[l] + 0.1;
    }
  }
  parts.push_back(housing);
  parts.insert(parts.end(), pieces.begin(), pieces.end());
  Fixture f(parts);
  Planner p(f.as, f.info);
  for (int k = 0; k < 8; ++k) p.setRequired(partitionOf(p, "disc" + std::to_string(k)), true);
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  CHECK(r.sequence.size() == 32);
  REQUIRE(r.phases.size() == 4);
  for (int ph = 0; ph < 4; ++ph) {
    CHECK(r.phases[ph].size() == 8);
    for (int x : r.phases[ph]) {
      const std::string& n = p.assembly().parts[p.tree().node(x).parts[0]].name;
      CHECK(n.rfind(names[3 - ph], 0) == 0);  // pins, rollers, rods, discs
    }
  }
  CHECK(replayCollision(p, r).empty());
}

TEST_CASE("extended motion: the bolt's polyline is swept exactly, straight up is futile") {
  std::vector<PartSpec> parts = {
      {"base",
       {B(0, 0, 0, 10, 4, 0.4), B(0, 0, 0.4, 10, 1, 1), B(0, 3, 0.4, 10, 4, 1), B(0, 1, 0.4, 1, 3, 1), B(9, 1, 0.4, 10, 3, 1),
        B(1, 1, 0.8, 7, 1.7, 1), B(1, 2.3, 0.8, 7, 3, 1)},
       true},
      {"bolt", {B(2.1, 1.1, 0.45, 2.9, 2.9, 0.75), B(2.35, 1.85, 0.75, 2.65, 2.15, 2.0)}},
      {"cap", {B(2, 1.5, 2.1, 3, 2.5, 2.4)}}};  // sits over the bolt
  Fixture f(parts, 16);
  Planner p(f.as, f.info);
  const int bolt = partitionOf(p, "bolt");
  p.setRequired(bolt, true);
  p.setExtendedMotion(bolt, {Vec3(5.5, 0, 0), Vec3(0, 0, 1)});
  CHECK(p.tree().node(bolt).extendedBlockers == std::vector<int>{});  // along the slot, up through the pocket
  const PlanResult& r = p.plan();
  REQUIRE(r.solved);
  REQUIRE(r.sequence.size() == 1);
  CHECK(r.sequence[0].action.type == ActionType::Extended);
  CHECK(replayCollision(p, r).empty());
  // Stopping short of the pocket: the lip blocks; straight up: the lip (fixed) and the cap.
  p.setExtendedMotion(bolt, {Vec3(3.0, 0, 0), Vec3(0, 0, 1)});
  CHECK(p.tree().node(bolt).extendedBlockers == std::vector<int>{0});
  p.setExtendedMotion(bolt, {Vec3(0, 0, 1)});
  CHECK(p.tree().node(bolt).extendedBlockers == std::vector<int>{0, 2});
  const PlanResult& r2 = p.plan();
  CHECK_FALSE(r2.solved);
  bool futile = false;
  for (const Problem& pr : r2.problems) futile = futile || (pr.partition == bolt && pr.reason == "futile");
  CHECK(futile);
  REQUIRE(p.undo());
  REQUIRE(p.undo());
  CHECK(p.plan().solved);
}
