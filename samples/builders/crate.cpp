// The cargo crate of Fig. 2.7 (Wilson's example, §2): a crate with a lid and cargo inside.
// The crate is marked fixed; the lid rests on the rim, a large crate of cargo on the floor and
// two small ones on top of it.
#include "samples/builders/cell_solid.h"
#include "samples/builders/samples.h"

namespace dismantle::samples {

std::vector<RawPart> crateParts() {
  CellSolidSpec crate;  // 100 x 60 x 50 outside, walls and floor 5 thick, open at the top
  crate.boxes = {{Vec3(0, 0, 0), Vec3(100, 60, 5)},   {Vec3(0, 0, 5), Vec3(100, 5, 50)},
                 {Vec3(0, 55, 5), Vec3(100, 60, 50)}, {Vec3(0, 5, 5), Vec3(5, 55, 50)},
                 {Vec3(95, 5, 5), Vec3(100, 55, 50)}};
  const Mesh small = box(Vec3(0, 0, 0), Vec3(20, 20, 10));
  return {
      {"crate", cellSolid(crate), Mat3::Identity(), Vec3::Zero()},
      {"lid", box(Vec3(0, 0, 50), Vec3(100, 60, 55)), Mat3::Identity(), Vec3::Zero()},
      {"cargo_large", box(Vec3(10, 10, 5), Vec3(60, 50, 35)), Mat3::Identity(), Vec3::Zero()},
      {"cargo_small", small, Mat3::Identity(), Vec3(15, 15, 35)},
      {"cargo_small", small, Mat3::Identity(), Vec3(38, 25, 35)},
  };
}

}  // namespace dismantle::samples
