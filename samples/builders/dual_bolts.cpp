// Fig. 3.3: two parts A and B held together by a pair of nuts and bolts. A's roof hangs over the
// bolt heads and B's floor lies under the nuts, so no bolt or nut has a free singular
// translation; each comes out with a dual motion (along its axis until it clears the plates,
// then sideways). Afterwards A and B part with singular motions. Cross-section in x-z, depth y.
#include "samples/builders/cell_solid.h"
#include "samples/builders/primitives.h"
#include "samples/builders/samples.h"

namespace dismantle::samples {

std::vector<RawPart> dualBoltParts() {
  constexpr int n = 24;
  const std::vector<CellSolidSpec::Hole> holesA = {{60, 20, 4, 20, 30}, {60, 40, 4, 20, 30}};
  const std::vector<CellSolidSpec::Hole> holesB = {{60, 20, 4, 30, 40}, {60, 40, 4, 30, 40}};
  CellSolidSpec a;  // web at the left, plate (z 20..30) and roof (z 84..94) reaching right
  a.boxes = {{Vec3(0, 0, 20), Vec3(10, 60, 94)}, {Vec3(10, 0, 20), Vec3(100, 60, 30)}, {Vec3(10, 0, 84), Vec3(100, 60, 94)}};
  a.holes = holesA, a.holeCell = 6, a.holeSegments = n;
  CellSolidSpec b;  // plate on A's plate (z 30..40), web at the right, floor (z -20..-10)
  b.boxes = {{Vec3(10, 0, 30), Vec3(100, 60, 40)}, {Vec3(100, 0, -20), Vec3(110, 60, 40)}, {Vec3(10, 0, -20), Vec3(100, 60, -10)}};
  b.holes = holesB, b.holeCell = 6, b.holeSegments = n;
  // Bolt: head z 40..46 on B, shank r4 down to z 12 through both plates and the nut (z 12..20).
  Mesh bolt = rotatedSnapped(hexBolt(12, 6, 4, 0, 34, n), rotationAbout(Vec3(1, 0, 0), 3.14159265358979323846));
  for (Vec3& v : bolt.vertices) v.z() += 46;
  const Mesh nut = hexNut(12, 4, 12, 20, n);
  return {
      {"A", cellSolid(a), Mat3::Identity(), Vec3::Zero()},
      {"B", cellSolid(b), Mat3::Identity(), Vec3::Zero()},
      {"bolt", bolt, Mat3::Identity(), Vec3(60, 20, 0)},
      {"bolt", bolt, Mat3::Identity(), Vec3(60, 40, 0)},
      {"nut", nut, Mat3::Identity(), Vec3(60, 20, 0)},
      {"nut", nut, Mat3::Identity(), Vec3(60, 40, 0)},
  };
}

}  // namespace dismantle::samples
