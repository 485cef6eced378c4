// The wheel: rotated copies share a mesh but not a group; each unit comes apart axle first.
#include <doctest/doctest.h>

#include <filesystem>

#include "engine/io/load.h"
#include "mesh_checks_util.h"
#include "samples/builders/samples.h"

using namespace dismantle;
using testing::blockerOf;

TEST_CASE("wheel: 33 parts, 4 meshes in memory, 25 groups, 25 meshes once rotations are baked into the OBJ") {
  const Assembly as = samples::buildSample(samples::sampleByName("wheel"));
  CHECK(as.parts.size() == 33);
  CHECK(as.meshes.size() == 4);
  CHECK(as.groups.size() == 25);
  CHECK(as.parts[*as.findPart("hub")].fixed);
  // The two brackets of a unit are one group; roller k and roller j are not.
  CHECK(as.parts[*as.findPart("bracket_3")].group == as.parts[*as.findPart("bracket_3#2")].group);
  CHECK(as.parts[*as.findPart("roller_1")].group != as.parts[*as.findPart("roller_2")].group);
  CHECK(as.groups[as.parts[*as.findPart("roller_2")].group].axesFromFile);
  const Assembly file = loadAssembly((std::filesystem::path(DISMANTLE_SOURCE_DIR) / "samples" / "wheel.obj").string());
  CHECK(file.meshes.size() == 25);
  CHECK(file.groups.size() == 25);
}

TEST_CASE("wheel: the axle slides out along its axis, then the roller leaves along the wheel axis or radially") {
  const Assembly as = samples::buildSample(samples::sampleByName("wheel"));
  const Vec3 Z(0, 0, 1);
  for (int k = 1; k <= 8; ++k) {
    const std::string id = std::to_string(k);
    CAPTURE(k);
    const Mat3& R = as.parts[*as.findPart("roller_" + id)].fileRotation;
    const Vec3 radial = R.col(0), tangential = R.col(2);
    CHECK(blockerOf(as, "axle_" + id, tangential) == "");
    CHECK(blockerOf(as, "axle_" + id, -tangential) == "");
    CHECK(blockerOf(as, "axle_" + id, Z) != "");
    CHECK(blockerOf(as, "roller_" + id, Z) == "axle_" + id);
    CHECK(blockerOf(as, "roller_" + id, radial) == "axle_" + id);
    CHECK(blockerOf(as, "roller_" + id, Z, {"axle_" + id}) == "");
    CHECK(blockerOf(as, "roller_" + id, -Z, {"axle_" + id}) == "");
    CHECK(blockerOf(as, "roller_" + id, radial, {"axle_" + id}) == "");
    CHECK(blockerOf(as, "roller_" + id, tangential, {"axle_" + id}) == "bracket_" + id);
    CHECK(blockerOf(as, "bracket_" + id, Z) == "axle_" + id);
    CHECK(blockerOf(as, "bracket_" + id, Z, {"axle_" + id, "roller_" + id}) == "");
    CHECK(blockerOf(as, "bracket_" + id + "#2", -Z, {"axle_" + id, "roller_" + id}) == "");
    CHECK(blockerOf(as, "bracket_" + id, radial, {"axle_" + id, "roller_" + id}) == "");
  }
}
