#pragma once
// Is a point inside the solid a closed triangle mesh bounds? Two forms (ARCHITECTURE practice 5):
// the generalised winding number (sum of signed solid angles, exact up to rounding, O(n) — the
// test oracle), and a BVH-accelerated signed ray-crossing count for repeated queries (mesh
// shrinking checks every moved vertex against the original solid, SPEC §3.2).
#include "engine/geometry/bvh.h"
#include "engine/geometry/mesh.h"

namespace dismantle {

// Generalised winding number of mesh around p: ≈1 inside a closed outward-oriented mesh, ≈0
// outside, fractional for open meshes or points on the surface.
double windingNumber(const Mesh& mesh, const Vec3& p);

class SolidInsideTest {
 public:
  // mesh must outlive this object.
  explicit SolidInsideTest(const Mesh& mesh);
  // Winding number by signed ray crossings (integer for closed meshes). Rays that pass too close
  // to an edge or vertex are retried along other fixed directions; if all are ambiguous (p on
  // the surface), falls back to the rounded generalised winding number.
  int winding(const Vec3& p) const;
  // Strictly inside for either orientation of the mesh (winding ≠ 0).
  bool inside(const Vec3& p) const { return winding(p) != 0; }

 private:
  // 0 = clean result in *w, 1 = ambiguous.
  bool castRay(const Vec3& p, const Vec3& dir, int* w) const;

  const Mesh& mesh_;
  Bvh bvh_;
};

}  // namespace dismantle
