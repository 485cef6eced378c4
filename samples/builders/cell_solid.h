#pragma once
// Blocky parts (plates with holes, channels, crates, frames) as one closed mesh: a union of
// axis-aligned boxes on a common grid, pierced by vertical round holes. Every grid cell is
// empty, solid, or a "hole cell" (a square around a hole of the same half-size for all holes
// of the part, so shared cell sides carry the same vertices from both sides and no T-junction
// appears). The boundary between solid and empty cells becomes the surface.
#include <vector>

#include "engine/geometry/mesh.h"

namespace dismantle::samples {

struct CellSolidSpec {
  struct Box {
    Vec3 lo, hi;
  };
  struct Hole {  // vertical (along z) round hole through the solid cells it meets
    double cx, cy, r, z0, z1;
  };
  std::vector<Box> boxes;
  std::vector<Hole> holes;
  double holeCell = 0;    // half-size of every hole's square cell (> r, dyadic)
  int holeSegments = 24;  // sides of each hole polygon (multiple of 8); same angles as circleRing
};

// Throws std::logic_error when the layout breaks the rules (a grid line through a hole cell,
// two holes of different radius stacked in one cell).
Mesh cellSolid(const CellSolidSpec& spec);

Mesh box(const Vec3& lo, const Vec3& hi);
// Plate [lo, hi] with through holes (cx, cy, r) along z, all of cell half-size holeCell.
struct PlateHole {
  double cx, cy, r;
};
Mesh plateWithHoles(const Vec3& lo, const Vec3& hi, const std::vector<PlateHole>& holes, double holeCell, int n);

}  // namespace dismantle::samples
