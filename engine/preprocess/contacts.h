#pragma once
// Contact information (§3.3.2, §4.1.4): the one-pair form used by computeContacts (stages.h).
#include "engine/geometry/bvh.h"
#include "engine/geometry/mesh.h"

namespace dismantle {

// Do the meshes A + offsetA and B + offsetB (world placements of two parts) come closer than D
// (minimum triangle–triangle distance < D, intersecting = 0)? Triangles are placed exactly as
// Mesh::translated does, so the answer equals the brute-force test on the world meshes.
// bvhA / bvhB are Bvh::ofTriangles of the untranslated meshes. Stops at the first close pair.
bool meshesCloserThan(const Mesh& A, const Bvh& bvhA, const Vec3& offsetA, const Mesh& B, const Bvh& bvhB,
                      const Vec3& offsetB, double D);

}  // namespace dismantle
