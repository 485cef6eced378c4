// Repeated constellations (issue 12, engine/plan/constellations.h): the copies of a bolt-and-nut
// stack are found wherever the same part groups sit shifted by one vector, and one fuseLike
// fuses the template and every copy in one undoable edit.
#include <doctest/doctest.h>

#include "engine/core/error.h"
#include "engine/plan/constellations.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

int idx(const Assembly& as, const std::string& name) { return *as.findPart(name); }

// Bolt (a pin) in a nut (a ring of four bars, a 0.1 gap around the pin) at x = 0, 10, 20; a
// fourth stack at x = 30 whose nut sits a little higher, so it is no copy.
std::vector<PartSpec> stacks() {
  std::vector<PartSpec> parts;
  for (int k = 0; k < 4; ++k) {
    const double x = 10.0 * k, z0 = k == 3 ? 1.5 : 1.0, z1 = z0 + 1, h = 0.6;
    parts.push_back({"bolt_" + std::to_string(k + 1), {{Vec3(x - 0.5, -0.5, 0), Vec3(x + 0.5, 0.5, 4)}}});
    parts.push_back({"nut_" + std::to_string(k + 1),
                     {{Vec3(x - 2, -2, z0), Vec3(x - h, 2, z1)}, {Vec3(x + h, -2, z0), Vec3(x + 2, 2, z1)},
                      {Vec3(x - h, -2, z0), Vec3(x + h, -h, z1)}, {Vec3(x - h, h, z0), Vec3(x + h, 2, z1)}}});
  }
  return parts;
}

}  // namespace

TEST_CASE("the copies of a stack are the same groups shifted by one vector") {
  const Assembly as = buildScene(stacks());
  const auto copies = constellationCopies(as, {idx(as, "bolt_1"), idx(as, "nut_1")});
  REQUIRE(copies.size() == 2);
  CHECK(copies[0] == std::vector<int>{idx(as, "bolt_2"), idx(as, "nut_2")});
  CHECK(copies[1] == std::vector<int>{idx(as, "bolt_3"), idx(as, "nut_3")});
  // From another copy the template is found like any other; the lifted stack never is.
  const auto fromThird = constellationCopies(as, {idx(as, "bolt_3"), idx(as, "nut_3")});
  CHECK(fromThird.size() == 2);
  CHECK(constellationCopies(as, {idx(as, "bolt_4"), idx(as, "nut_4")}).empty());
}

TEST_CASE("fuseLike fuses the stack and each copy in one edit, undone as one") {
  const Assembly as = buildScene(stacks());
  const StaticInfo info = sweepStaticInfo(as);
  Planner p(as, info);
  const PartitionTree before = p.tree();
  const auto leaf = [&](const char* name) { return p.tree().leafOf(idx(as, name)); };
  const std::vector<int> fused = p.fuseLike({leaf("bolt_1"), leaf("nut_1")});
  REQUIRE(fused.size() == 3);
  for (int k = 0; k < 3; ++k) {
    const std::vector<int> expected = {idx(as, "bolt_" + std::to_string(k + 1)), idx(as, "nut_" + std::to_string(k + 1))};
    CHECK(p.tree().node(fused[k]).parts == expected);
  }
  CHECK(p.tree().node(leaf("bolt_4")).parent == PartitionTree::kRoot);
  REQUIRE(p.undo());
  CHECK(p.tree() == before);

  SUBCASE("a copy partitioned otherwise is left alone") {
    p.fuse({leaf("nut_2"), leaf("bolt_4")});
    const std::vector<int> again = p.fuseLike({leaf("bolt_1"), leaf("nut_1")});
    CHECK(again.size() == 2);  // the template and the third stack
    CHECK(p.tree().node(again[1]).parts == std::vector<int>{idx(as, "bolt_3"), idx(as, "nut_3")});
  }
}
