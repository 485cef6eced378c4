#pragma once
// Closing the cracks of CAD tessellations. STEP/glTF exports tessellate every B-rep face on its
// own: neighbouring patches meet at vertices that differ in the last digits, or a patch's vertex
// lies inside the neighbour's longer edge (a T-junction). The solid is closed in intent but the
// mesh is not, so it only gets the weaker surface culling and its rims make C-space huge
// (2CylinderEngine: 15 % boundary edges in its largest group, 99 % of them within 1e-4 of the
// diagonal from another patch). Closing them moves no vertex by more than the tolerance, far
// below the shrinking that follows (σ = 2 % of the diagonal by default).
#include <cstddef>

#include "engine/geometry/mesh.h"

namespace dismantle {

struct CrackRepairReport {
  std::size_t weldedVertices = 0;  // boundary vertices merged onto one within the tolerance
  std::size_t splitEdges = 0;      // boundary edges split at a vertex lying on them (T-junctions)
  std::size_t filledHoles = 0;     // holes of one missing triangle, filled
  std::size_t boundaryEdgesBefore = 0, boundaryEdgesAfter = 0;
  bool applied = false;  // the repair left fewer edge defects, and its mesh was returned
};

// Welds boundary vertices within `tolerance` (and within half the shortest edge at either, so a
// dense rim never collapses onto itself; never two ends of one edge), then splits boundary edges
// at boundary vertices as close to their interior, fills holes of one missing triangle (loops of
// three boundary edges, at most a quarter of the mesh's diagonal around: slivers between
// tessellations of different resolution), and drops the triangles and vertices that welding
// collapses. Interior vertices never move. Returns the repaired mesh only
// if it has fewer boundary, non-manifold and misoriented edges than the input, else the input.
Mesh closeCracks(const Mesh& mesh, double tolerance, CrackRepairReport* report = nullptr);

}  // namespace dismantle
