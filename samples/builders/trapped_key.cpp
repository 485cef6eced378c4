// Issue 12's fallback (Li et al. 2008, "largest detachable"): a key D sits in a pocket in the
// floor of a fixed frame A, under the interlocked combs B and C of Fig. 3.5. Every set holding D
// that could leave in one direction reaches A (up: C, then B, then A's roof; sideways: the
// pocket), so fusing D with anything does not help. What helps is a set *without* D: B+C slide
// out along +x together, after which D lifts out through the hole in A's roof.
#include "samples/builders/cell_solid.h"
#include "samples/builders/samples.h"

namespace dismantle::samples {

std::vector<RawPart> trappedKeyParts() {
  CellSolidSpec a;  // fused_pair's tunnel (cavity x 10..100, y 10..50, z 10..40), a pocket in its
                    // floor at x 25..35, y 20..40, z 4..10 and a hole of the same size in its roof
  a.boxes = {{Vec3(0, 0, 0), Vec3(100, 60, 4)},     {Vec3(0, 0, 4), Vec3(25, 60, 10)},
             {Vec3(35, 0, 4), Vec3(100, 60, 10)},   {Vec3(25, 0, 4), Vec3(35, 20, 10)},
             {Vec3(25, 40, 4), Vec3(35, 60, 10)},   {Vec3(0, 0, 40), Vec3(25, 60, 50)},
             {Vec3(35, 0, 40), Vec3(100, 60, 50)},  {Vec3(25, 0, 40), Vec3(35, 20, 50)},
             {Vec3(25, 40, 40), Vec3(35, 60, 50)},  {Vec3(0, 0, 10), Vec3(100, 10, 40)},
             {Vec3(0, 50, 10), Vec3(100, 60, 40)},  {Vec3(0, 10, 10), Vec3(10, 50, 40)}};
  CellSolidSpec b;  // bar on top, two teeth down (as fused_pair's B)
  b.boxes = {{Vec3(20, 10, 30), Vec3(90, 50, 40)}, {Vec3(40, 10, 20), Vec3(50, 50, 30)}, {Vec3(60, 10, 20), Vec3(70, 50, 30)}};
  CellSolidSpec c;  // bar at the bottom over the pocket, one tooth up between B's teeth
  c.boxes = {{Vec3(20, 10, 10), Vec3(90, 50, 20)}, {Vec3(50, 10, 20), Vec3(60, 50, 30)}};
  CellSolidSpec d;  // the key, filling the pocket
  d.boxes = {{Vec3(25, 20, 4), Vec3(35, 40, 10)}};
  return {
      {"A", cellSolid(a), Mat3::Identity(), Vec3::Zero()},
      {"B", cellSolid(b), Mat3::Identity(), Vec3::Zero()},
      {"C", cellSolid(c), Mat3::Identity(), Vec3::Zero()},
      {"D", cellSolid(d), Mat3::Identity(), Vec3::Zero()},
  };
}

}  // namespace dismantle::samples
