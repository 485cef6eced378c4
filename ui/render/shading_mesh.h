#pragma once
// Turns a part group's triangle mesh into what the GPU draws: one vertex per triangle corner
// with a crease-aware normal (smooth across faces that meet at less than kCreaseDeg, sharp edges
// otherwise), so both cylinders and machined edges of CAD parts look right. Vertices that share
// a position share normals even when the file did not weld them.
#include <vector>

#include "engine/geometry/mesh.h"

namespace dismantle::ui {

struct ShadingVertex {
  float position[3];
  float normal[3];
};

inline constexpr double kCreaseDeg = 35.0;

// One ShadingVertex per triangle corner (3 per triangle, in triangle order).
std::vector<ShadingVertex> buildShadingVertices(const Mesh& mesh);

}  // namespace dismantle::ui
