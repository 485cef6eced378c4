// Fig. 3.7 / 3.15: stacks in a separating structure. The separator (base plate, outer walls and an
// elevated middle panel) holds two snug stacks of four plates each. Each stack comes apart
// strictly top down along +z; no plate of one stack ever blocks one of the other, and with the
// separator marked, those pairs need no evaluation at all (§3.3.5.4).
#include <string>

#include "samples/builders/cell_solid.h"
#include "samples/builders/samples.h"

namespace dismantle::samples {

std::vector<RawPart> separatorParts() {
  CellSolidSpec s;  // compartments x 10..50 and 60..100, y 10..50, floor at z 10; walls to 60
  s.boxes = {{Vec3(0, 0, 0), Vec3(110, 60, 10)},    {Vec3(0, 0, 10), Vec3(10, 60, 60)},   {Vec3(100, 0, 10), Vec3(110, 60, 60)},
             {Vec3(10, 0, 10), Vec3(100, 10, 60)},  {Vec3(10, 50, 10), Vec3(100, 60, 60)}, {Vec3(50, 10, 10), Vec3(60, 50, 60)},
             {Vec3(50, 0, 60), Vec3(60, 60, 100)}};
  std::vector<RawPart> parts = {{"separator", cellSolid(s), Mat3::Identity(), Vec3::Zero()}};
  const Mesh plate = box(Vec3(0, 0, 0), Vec3(40, 40, 10));
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k < 4; ++k)
      parts.push_back({std::string(side == 0 ? "left_" : "right_") + std::to_string(k + 1), plate, Mat3::Identity(),
                       Vec3(side == 0 ? 10 : 60, 10, 10 + 10 * k)});
  return parts;
}

}  // namespace dismantle::samples
