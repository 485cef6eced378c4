// rocker_cover (issue 17): arm and spacer are captive on the shaft, the three leave as one set
// after the cover; brute-force motion on the original meshes, as samples/README.md says.
#include <doctest/doctest.h>

#include "mesh_checks_util.h"
#include "samples/builders/samples.h"

using namespace dismantle;
using testing::blockerOf;

namespace {

const Vec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);

// Every part but these, as "gone": a pair on its own, as unity detection sees it (§4.1.5.4).
std::vector<std::string> allBut(const Assembly& as, const std::vector<std::string>& keep) {
  std::vector<std::string> gone;
  for (const Part& p : as.parts)
    if (std::find(keep.begin(), keep.end(), p.name) == keep.end()) gone.push_back(p.name);
  return gone;
}

std::vector<Vec3> directions() {
  std::vector<Vec3> out = {X, -X, Y, -Y, Z, -Z};
  for (int sx : {-1, 1})
    for (int sz : {-1, 1}) out.push_back(Vec3(sx, 0.3, sz).normalized());
  return out;
}

}  // namespace

TEST_CASE("rocker_cover: arm and spacer cannot leave the shaft, nor the shaft either of them") {
  const Assembly as = samples::buildSample(samples::sampleByName("rocker_cover"));
  for (const char* captive : {"rocker_arm", "spacer"})
    for (const Vec3& d : directions()) {
      CAPTURE(captive);
      CAPTURE(d.transpose());
      const auto pair = allBut(as, {"rocker_shaft", captive});
      CHECK(blockerOf(as, captive, d, pair) == "rocker_shaft");
      CHECK(blockerOf(as, "rocker_shaft", d, pair) == captive);
    }
  // Arm and spacer alone are no unity: the arm slides off the spacer's end.
  CHECK(blockerOf(as, "rocker_arm", -X, allBut(as, {"rocker_arm", "spacer"})) == "");
  CHECK(blockerOf(as, "rocker_arm", X, allBut(as, {"rocker_arm", "spacer"})) == "spacer");
}

TEST_CASE("rocker_cover: clamps and cap first, then the cover, then the shaft set along +z") {
  const Assembly as = samples::buildSample(samples::sampleByName("rocker_cover"));
  CHECK(as.parts[*as.findPart("head")].fixed);
  for (const char* top : {"clamp_left", "clamp_right", "oil_cap"}) CHECK(blockerOf(as, top, Z) == "");
  CHECK(blockerOf(as, "cover", Z) != "");
  CHECK(blockerOf(as, "cover", Z, {"clamp_left", "clamp_right"}) == "oil_cap");
  CHECK(blockerOf(as, "cover", Z, {"clamp_left", "clamp_right", "oil_cap"}) == "");
  const std::vector<int> set = {*as.findPart("rocker_shaft"), *as.findPart("rocker_arm"), *as.findPart("spacer")};
  const std::vector<int> lidGone = {*as.findPart("clamp_left"), *as.findPart("clamp_right"), *as.findPart("oil_cap")};
  std::vector<int> coverGone = lidGone;
  coverGone.push_back(*as.findPart("cover"));
  CHECK(testing::firstBlockerOfSet(as, set, Z, 1.0, as.diameter, lidGone) == "cover");
  CHECK(testing::firstBlockerOfSet(as, set, Z, 1.0, as.diameter, coverGone) == "");
  // Sideways the set stays blocked by the cover's walls, and the arm alone never comes free.
  CHECK(testing::firstBlockerOfSet(as, set, Y, 1.0, as.diameter, lidGone) == "cover");
  CHECK(blockerOf(as, "rocker_arm", Z, {"clamp_left", "clamp_right", "oil_cap", "cover"}) == "rocker_shaft");
}
