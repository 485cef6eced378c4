// Fig. 3.6: five parts and a fixed base; E is required and D is heavy. E sits at the closed end of
// a channel in the base: D lies on top of it, and B, C (identical) and the low block A line the
// channel towards its open end (-x). The shortest plan lifts D then E (+z); designating E's
// removal as -x forces the plan A, B, C, then E, leaving D alone.
#include "samples/builders/cell_solid.h"
#include "samples/builders/samples.h"

namespace dismantle::samples {

std::vector<RawPart> heavyPartParts() {
  CellSolidSpec base;  // channel x -30..90, y 10..50, z 10..40, closed at x = 90..100
  base.boxes = {{Vec3(-30, 0, 0), Vec3(100, 60, 10)}, {Vec3(-30, 0, 10), Vec3(100, 10, 40)},
                {Vec3(-30, 50, 10), Vec3(100, 60, 40)}, {Vec3(90, 10, 10), Vec3(100, 50, 40)}};
  const Mesh block = box(Vec3(0, 0, 0), Vec3(30, 40, 30));
  return {
      {"base", cellSolid(base), Mat3::Identity(), Vec3::Zero()},
      {"A", box(Vec3(-30, 10, 10), Vec3(0, 50, 30)), Mat3::Identity(), Vec3::Zero()},
      {"B", block, Mat3::Identity(), Vec3(0, 10, 10)},
      {"C", block, Mat3::Identity(), Vec3(30, 10, 10)},
      {"D", box(Vec3(60, 0, 40), Vec3(100, 60, 70)), Mat3::Identity(), Vec3::Zero()},
      {"E", block, Mat3::Identity(), Vec3(60, 10, 10)},
  };
}

}  // namespace dismantle::samples
