// The thesis-figure samples do what samples/README.md says, by brute-force motion on the
// original meshes (each step tested for volume overlap; touching and sliding are free).
#include <doctest/doctest.h>

#include "mesh_checks_util.h"
#include "samples/builders/samples.h"

using namespace dismantle;
using testing::blockerOf;

namespace {
const Vec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
const std::vector<Vec3> kSideways = {X, -X, Y, -Y};
const std::vector<Vec3> kAxes = {X, -X, Y, -Y, Z, -Z};
Assembly sample(const char* name) { return samples::buildSample(samples::sampleByName(name)); }
int id(const Assembly& as, const std::string& n) { return *as.findPart(n); }
}  // namespace

TEST_CASE("crate (Fig. 2.7): the lid comes off first, then the small cargo, then the large") {
  const Assembly as = sample("crate");
  CHECK(as.parts[id(as, "crate")].fixed);
  CHECK(blockerOf(as, "lid", Z) == "");
  CHECK(blockerOf(as, "lid", -Z) != "");
  for (const Vec3& d : kSideways) CHECK(blockerOf(as, "lid", d) == "");
  CHECK(blockerOf(as, "cargo_small", Z) == "lid");
  CHECK(blockerOf(as, "cargo_small#2", Z) == "lid");
  CHECK(blockerOf(as, "cargo_small", -X) == "crate");
  CHECK(blockerOf(as, "cargo_small", X) == "cargo_small#2");
  CHECK(blockerOf(as, "cargo_small", Z, {"lid"}) == "");
  CHECK(blockerOf(as, "cargo_large", Z, {"lid"}) == "cargo_small");
  CHECK(blockerOf(as, "cargo_large", Z, {"lid", "cargo_small"}) == "cargo_small#2");
  CHECK(blockerOf(as, "cargo_large", Z, {"lid", "cargo_small", "cargo_small#2"}) == "");
  for (const Vec3& d : kSideways) CHECK(blockerOf(as, "cargo_large", d, {"lid"}) == "crate");
}

TEST_CASE("dual_bolts (Fig. 3.3): bolts and nuts have no singular motion but a dual one") {
  const Assembly as = sample("dual_bolts");
  for (const char* part : {"bolt", "bolt#2", "nut", "nut#2"})
    for (const Vec3& d : kAxes) {
      CAPTURE(part);
      CAPTURE(d.transpose());
      CHECK(blockerOf(as, part, d) != "");
    }
  // Bolt at y = 20: up 30 (free up to 38, the roof), then -y; up 20 leaves the shank in B.
  CHECK(testing::firstBlocker(as, id(as, "bolt"), Z, 0.5, 37.5) == "");
  CHECK(blockerOf(as, "bolt", -Y, {}, 30 * Z) == "");
  CHECK(blockerOf(as, "bolt", -Y, {}, 20 * Z) == "B");
  CHECK(blockerOf(as, "bolt#2", Y, {}, 30 * Z) == "");
  CHECK(blockerOf(as, "bolt", Z) == "A");
  // Nut at y = 20: down 10 (free down to 22, the floor), then -y; down 4 still on the shank.
  CHECK(testing::firstBlocker(as, id(as, "nut"), -Z, 0.5, 21.5) == "");
  CHECK(blockerOf(as, "nut", -Y, {}, -10 * Z) == "");
  CHECK(blockerOf(as, "nut", -Y, {}, -4 * Z) == "bolt");
  // Without nuts and bolts, A and B part with singular motions.
  const std::vector<std::string> fasteners = {"bolt", "bolt#2", "nut", "nut#2"};
  CHECK(blockerOf(as, "A", -X, fasteners) == "");
  CHECK(blockerOf(as, "B", X, fasteners) == "");
  CHECK(blockerOf(as, "A", -X, {"bolt", "nut", "nut#2"}) == "bolt#2");
}

TEST_CASE("fused_pair (Fig. 3.5): B and C are stuck alone and free together") {
  const Assembly as = sample("fused_pair");
  CHECK(as.parts[id(as, "A")].fixed);
  for (const char* part : {"B", "C"})
    for (const Vec3& d : kAxes) {
      CAPTURE(part);
      CAPTURE(d.transpose());
      CHECK(blockerOf(as, part, d) != "");
    }
  const std::vector<int> bc = {id(as, "B"), id(as, "C")};
  CHECK(testing::firstBlockerOfSet(as, bc, X, 1.0, as.diameter) == "");
  CHECK(testing::firstBlockerOfSet(as, bc, -X, 1.0, as.diameter) == "A");
  CHECK(testing::firstBlockerOfSet(as, bc, Z, 1.0, as.diameter) == "A");
  // Out of the frame, B lifts off C (and C drops away from B).
  CHECK(blockerOf(as, "B", Z, {"A"}) == "");
  CHECK(blockerOf(as, "B", X, {"A"}) == "C");
  CHECK(blockerOf(as, "C", -Z, {"A"}) == "");
}

TEST_CASE("trapped_key (issue 12): the key is held along every axis until B and C have left together") {
  const Assembly as = sample("trapped_key");
  CHECK(as.parts[id(as, "A")].fixed);
  for (const char* part : {"B", "C", "D"})
    for (const Vec3& d : kAxes) {
      CAPTURE(part);
      CAPTURE(d.transpose());
      CHECK(blockerOf(as, part, d) != "");
    }
  // Every set holding D is held: up, C rests on D, B on C and A's roof over B; sideways the pocket.
  CHECK(blockerOf(as, "D", Z) == "C");
  const std::vector<int> bcd = {id(as, "B"), id(as, "C"), id(as, "D")};
  for (const Vec3& d : kAxes) CHECK(testing::firstBlockerOfSet(as, bcd, d, 1.0, as.diameter) == "A");
  // B and C leave together along +x only, over the key; then the key lifts out through the roof.
  const std::vector<int> bc = {id(as, "B"), id(as, "C")};
  CHECK(testing::firstBlockerOfSet(as, bc, X, 1.0, as.diameter) == "");
  CHECK(testing::firstBlockerOfSet(as, bc, -X, 1.0, as.diameter) == "A");
  CHECK(testing::firstBlockerOfSet(as, bc, Z, 1.0, as.diameter) == "A");
  CHECK(blockerOf(as, "D", Z, {"B", "C"}) == "");
  CHECK(blockerOf(as, "D", X, {"B", "C"}) == "A");
}

TEST_CASE("separator_stacks (Fig. 3.7/3.15): each stack top down, the stacks never meet") {
  const Assembly as = sample("separator_stacks");
  CHECK(as.parts[id(as, "separator")].separator);
  for (const std::string side : {"left_", "right_"}) {
    CHECK(blockerOf(as, side + "4", Z) == "");
    for (int k = 1; k <= 3; ++k) CHECK(blockerOf(as, side + std::to_string(k), Z) == side + std::to_string(k + 1));
    for (int k = 1; k <= 4; ++k)
      for (const Vec3& d : kSideways) CHECK(blockerOf(as, side + std::to_string(k), d) == "separator");
  }
  // Lifted above its walls (z 60) a left plate moving +x meets the panel, not the right stack.
  CHECK(blockerOf(as, "left_4", X, {}, 15 * Z) == "separator");
  CHECK(blockerOf(as, "left_4", X, {}, 60 * Z) == "");
}

TEST_CASE("heavy_part (Fig. 3.6): E comes out under D (+z) or, avoiding D, along -x after A, B, C") {
  const Assembly as = sample("heavy_part");
  CHECK(as.parts[id(as, "base")].fixed);
  CHECK(blockerOf(as, "D", Z) == "");
  CHECK(blockerOf(as, "E", Z) == "D");
  CHECK(blockerOf(as, "E", Z, {"D"}) == "");
  CHECK(blockerOf(as, "E", -X) == "C");
  CHECK(blockerOf(as, "E", -X, {"C"}) == "B");
  CHECK(blockerOf(as, "E", -X, {"B", "C"}) == "A");
  CHECK(blockerOf(as, "E", -X, {"A", "B", "C"}) == "");
  CHECK(blockerOf(as, "E", X) == "base");
  CHECK(blockerOf(as, "A", -X) == "");
  CHECK(blockerOf(as, "B", Z) == "");
  CHECK(blockerOf(as, "C", Z) == "");
  CHECK(blockerOf(as, "C", -X) == "B");
}

TEST_CASE("block grids (Table 3.1): one group, every cube free along an outward axis") {
  for (const char* name : {"blocks_64x1x1", "blocks_3x2x2", "blocks_3x3x2"}) {
    CAPTURE(name);
    const Assembly as = sample(name);
    CHECK(as.meshes.size() == 1);
    for (const Part& p : as.parts) {
      const Vec3 c = as.partBox(p.index).center(), mid = as.bbox.center();
      const Vec3 out = c.z() > mid.z() ? Z : c.z() < mid.z() ? -Z : c.y() > mid.y() ? Y : -Y;
      CAPTURE(p.name);
      CHECK(blockerOf(as, p.name, out, {}, Vec3::Zero(), 2.0) == "");
    }
  }
}
