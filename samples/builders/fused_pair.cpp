// Fig. 3.5: three parts that only come apart when two are fused. A frame A (a tunnel closed at
// -x, open at +x; marked fixed) holds two combs B (top) and C (bottom) whose teeth interlock along
// x and which fill the tunnel's height. Alone, neither comb can move; fused, B+C slides out
// along +x, and outside the frame B lifts off C. (A itself must be fixed: whenever B+C is free
// along d, A is free along -d, so an unfixed A would simply leave.)
#include "samples/builders/cell_solid.h"
#include "samples/builders/samples.h"

namespace dismantle::samples {

std::vector<RawPart> fusedPairParts() {
  CellSolidSpec a;  // cavity x 10..100, y 10..50, z 10..40
  a.boxes = {{Vec3(0, 0, 0), Vec3(100, 60, 10)},  {Vec3(0, 0, 40), Vec3(100, 60, 50)}, {Vec3(0, 0, 10), Vec3(100, 10, 40)},
             {Vec3(0, 50, 10), Vec3(100, 60, 40)}, {Vec3(0, 10, 10), Vec3(10, 50, 40)}};
  CellSolidSpec b;  // bar on top, two teeth down
  b.boxes = {{Vec3(20, 10, 30), Vec3(90, 50, 40)}, {Vec3(40, 10, 20), Vec3(50, 50, 30)}, {Vec3(60, 10, 20), Vec3(70, 50, 30)}};
  CellSolidSpec c;  // bar at the bottom, one tooth up between B's teeth
  c.boxes = {{Vec3(20, 10, 10), Vec3(90, 50, 20)}, {Vec3(50, 10, 20), Vec3(60, 50, 30)}};
  return {
      {"A", cellSolid(a), Mat3::Identity(), Vec3::Zero()},
      {"B", cellSolid(b), Mat3::Identity(), Vec3::Zero()},
      {"C", cellSolid(c), Mat3::Identity(), Vec3::Zero()},
  };
}

}  // namespace dismantle::samples
