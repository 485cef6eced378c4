// Issue 17's Inventor-style case: a rocker assembly under a cover, on a fixed cylinder head. The
// rocker shaft has a collar at each end; between the collars sit the rocker arm and a spacer, both
// threaded on the shaft. Neither can leave the shaft by any evaluated motion (the collars stop
// them along the axis, the shaft holds them every other way), so preprocessing reports the unities
// (shaft, arm) and (shaft, spacer) and the planner fuses the three parts (§3.4.1.1). Requiring the
// arm, the plan takes the three out as one step once the clamps, the oil cap and the cover are off.
// Everything is boxes: contacts are exact faces.
#include "samples/builders/cell_solid.h"
#include "samples/builders/samples.h"

namespace dismantle::samples {
namespace {

// Square ring around the shaft's bar (y 15..25, z 30..40) from x0 to x1, outer y 12..28, z 27..43.
std::vector<CellSolidSpec::Box> ringBoxes(double x0, double x1) {
  return {{Vec3(x0, 12, 27), Vec3(x1, 28, 30)},
          {Vec3(x0, 12, 40), Vec3(x1, 28, 43)},
          {Vec3(x0, 12, 30), Vec3(x1, 15, 40)},
          {Vec3(x0, 25, 30), Vec3(x1, 28, 40)}};
}

}  // namespace

std::vector<RawPart> rockerCoverParts() {
  // Bar x 10..110 with collars 24 x 24 at both ends: wide enough over the rings (16 x 16) that
  // shrinking both (§3.3.4) leaves the axial stop in place.
  CellSolidSpec shaft;
  shaft.boxes = {{Vec3(18, 15, 30), Vec3(102, 25, 40)},
                 {Vec3(10, 8, 23), Vec3(18, 32, 47)},
                 {Vec3(102, 8, 23), Vec3(110, 32, 47)}};
  CellSolidSpec arm;  // ring x 18..60 with the lever toward +y (inside the cover's y 4..36)
  arm.boxes = ringBoxes(18, 60);
  arm.boxes.push_back({Vec3(30, 28, 30), Vec3(44, 34, 40)});
  CellSolidSpec spacer;
  spacer.boxes = ringBoxes(60, 102);
  CellSolidSpec cover;  // open at the bottom: x 0..120, y 0..40, z 10..56, walls and top 4
  cover.boxes = {{Vec3(0, 0, 52), Vec3(120, 40, 56)},
                 {Vec3(0, 0, 10), Vec3(120, 4, 52)},
                 {Vec3(0, 36, 10), Vec3(120, 40, 52)},
                 {Vec3(0, 4, 10), Vec3(4, 36, 52)},
                 {Vec3(116, 4, 10), Vec3(120, 36, 52)}};
  CellSolidSpec clampLeft;  // stands on the head beside the cover, hooks over its top edge
  clampLeft.boxes = {{Vec3(-6, 14, 10), Vec3(0, 26, 60)}, {Vec3(0, 14, 56), Vec3(8, 26, 60)}};
  CellSolidSpec clampRight;
  clampRight.boxes = {{Vec3(120, 14, 10), Vec3(126, 26, 60)}, {Vec3(112, 14, 56), Vec3(120, 26, 60)}};
  const Mesh pedestal = box(Vec3(10, 8, 10), Vec3(18, 32, 23));  // under a collar
  return {
      {"head", box(Vec3(-12, -4, 0), Vec3(132, 44, 10)), Mat3::Identity(), Vec3::Zero()},
      {"pedestal", pedestal, Mat3::Identity(), Vec3::Zero()},
      {"pedestal", pedestal, Mat3::Identity(), Vec3(92, 0, 0)},
      {"rocker_shaft", cellSolid(shaft), Mat3::Identity(), Vec3::Zero()},
      {"rocker_arm", cellSolid(arm), Mat3::Identity(), Vec3::Zero()},
      {"spacer", cellSolid(spacer), Mat3::Identity(), Vec3::Zero()},
      {"cover", cellSolid(cover), Mat3::Identity(), Vec3::Zero()},
      {"oil_cap", box(Vec3(50, 12, 56), Vec3(70, 28, 64)), Mat3::Identity(), Vec3::Zero()},
      {"clamp_left", cellSolid(clampLeft), Mat3::Identity(), Vec3::Zero()},
      {"clamp_right", cellSolid(clampRight), Mat3::Identity(), Vec3::Zero()},
  };
}

}  // namespace dismantle::samples
