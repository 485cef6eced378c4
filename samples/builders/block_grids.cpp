// Table 3.1's block grids: nx x ny x nz unit cubes (10 mm) touching face to face; one group.
#include <string>

#include "samples/builders/cell_solid.h"
#include "samples/builders/samples.h"

namespace dismantle::samples {

std::vector<RawPart> blockGridParts(int nx, int ny, int nz) {
  const Mesh cube = box(Vec3(0, 0, 0), Vec3(10, 10, 10));
  std::vector<RawPart> parts;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        parts.push_back({"block_" + std::to_string(i) + "_" + std::to_string(j) + "_" + std::to_string(k), cube,
                         Mat3::Identity(), Vec3(10.0 * i, 10.0 * j, 10.0 * k)});
  return parts;
}

}  // namespace dismantle::samples
