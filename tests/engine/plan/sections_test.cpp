// Separator sections (§3.3.1, engine/preprocess/sections.h): the stacks of Fig. 3.7 lie in two
// sections; parts of different sections are never fused (by the user, by unities, by suggestions);
// a part through a separator's wall joins the two sides; without a separator there is one section.
#include <doctest/doctest.h>

#include <algorithm>

#include "engine/core/error.h"
#include "engine/plan/suggestions.h"
#include "engine/preprocess/sections.h"
#include "sample_prep_util.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::test;

namespace {

int partIndex(const Assembly& as, const std::string& name) { return *as.findPart(name); }

}  // namespace

TEST_CASE("separator_stacks: the elevated panel divides the two stacks into two sections") {
  const PreparedSample& s = preparedSample("separator_stacks");
  const Sections sec = separatorSections(s.as, s.info.separator, s.info.contacts);
  CHECK(sec.count == 2);
  CHECK(sec.ofPart[partIndex(s.as, "separator")] == -1);
  for (const char* side : {"left_", "right_"})
    for (int k = 2; k <= 4; ++k) {
      const std::string first = std::string(side) + "1", other = std::string(side) + std::to_string(k);
      CAPTURE(other);
      CHECK(sec.ofPart[partIndex(s.as, other)] == sec.ofPart[partIndex(s.as, first)]);
    }
  CHECK(sec.ofPart[partIndex(s.as, "left_1")] != sec.ofPart[partIndex(s.as, "right_1")]);

  SUBCASE("without the separator flag the assembly is one section") {
    const Sections one = separatorSections(s.as, std::vector<bool>(s.as.parts.size(), false), s.info.contacts);
    CHECK(one.count == 1);
    CHECK(std::all_of(one.ofPart.begin(), one.ofPart.end(), [](int k) { return k == 0; }));
  }
}

TEST_CASE("fusing parts of two sections is refused with the reason, within one section it is done") {
  const PreparedSample& s = preparedSample("separator_stacks");
  Planner p(s.as, s.info);
  const int l1 = *p.partitionByPartName("left_1"), l2 = *p.partitionByPartName("left_2");
  const int r1 = *p.partitionByPartName("right_1");
  try {
    p.fuse({l1, r1});
    FAIL("fused across the separator");
  } catch (const Error& e) {
    const std::string what = e.what();
    CHECK(what.find("different sections") != std::string::npos);
    CHECK(what.find("'separator'") != std::string::npos);
    CHECK(what.find("left_1") != std::string::npos);
  }
  CHECK_FALSE(p.canUndo());  // the refused edit left nothing behind
  const int fused = p.fuse({l1, l2});
  CHECK(p.tree().node(fused).parts.size() == 2);
}

TEST_CASE("a unity pair across sections stays two partitions, one within a section is fused") {
  const PreparedSample& s = preparedSample("separator_stacks");
  StaticInfo info = s.info;
  const int l1 = partIndex(s.as, "left_1"), l2 = partIndex(s.as, "left_2"), r1 = partIndex(s.as, "right_1");
  info.unities = {{std::min(l1, r1), std::max(l1, r1)}, {std::min(l1, l2), std::max(l1, l2)}};
  std::sort(info.unities.begin(), info.unities.end());
  Planner p(s.as, info);
  const auto& tree = p.tree();
  const int parentL1 = tree.node(tree.leafOf(l1)).parent;
  CHECK(parentL1 != PartitionTree::kRoot);  // fused with left_2
  CHECK(tree.node(tree.leafOf(l2)).parent == parentL1);
  CHECK(tree.node(tree.leafOf(r1)).parent == PartitionTree::kRoot);
}

TEST_CASE("a bolt through the separator's wall joins the sections on both sides") {
  // A closed box with a middle wall: two sealed compartments, a plate in each; the bolt passes
  // through the wall and touches neither plate.
  std::vector<PartSpec> parts = {
      {"box",
       {{Vec3(0, 0, 0), Vec3(21, 10, 1)}, {Vec3(0, 0, 9), Vec3(21, 10, 10)}, {Vec3(0, 0, 1), Vec3(1, 10, 9)},
        {Vec3(20, 0, 1), Vec3(21, 10, 9)}, {Vec3(1, 0, 1), Vec3(20, 1, 9)}, {Vec3(1, 9, 1), Vec3(20, 10, 9)},
        {Vec3(10, 1, 1), Vec3(11, 9, 9)}},
       true},
      {"plate_left", {{Vec3(2, 2, 2), Vec3(8, 8, 3)}}},
      {"plate_right", {{Vec3(13, 2, 2), Vec3(19, 8, 3)}}},
  };
  Assembly as = buildScene(parts);
  std::vector<bool> separator(as.parts.size(), false);
  separator[partIndex(as, "box")] = true;
  const Sections sealed = separatorSections(as, separator, {});
  CHECK(sealed.count == 2);
  CHECK_FALSE(sealed.same(partIndex(as, "plate_left"), partIndex(as, "plate_right")));

  parts.push_back({"bolt", {{Vec3(6, 4.5, 6), Vec3(15, 5.5, 7)}}});
  as = buildScene(parts);
  separator.assign(as.parts.size(), false);
  separator[partIndex(as, "box")] = true;
  const Sections bolted = separatorSections(as, separator, {});
  CHECK(bolted.count == 1);
  CHECK(bolted.same(partIndex(as, "plate_left"), partIndex(as, "plate_right")));

  SUBCASE("parts in contact join each other without a region in common") {
    parts.pop_back();
    as = buildScene(parts);
    const int a = partIndex(as, "plate_left"), b = partIndex(as, "plate_right");
    const Sections touching = separatorSections(as, separator, {{std::min(a, b), std::max(a, b)}});
    CHECK(touching.count == 1);
  }
}
