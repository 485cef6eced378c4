#pragma once
// Small scenes for the blocking tests: closed meshes (boxes, tetrahedra, L-prisms), random
// gapped scenes, and a minimal prepare step (world axes, duals of perpendicular pairs, optional
// extra directions) so that the blocking stage can be tested without the pipeline.
#include <random>
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/preprocess/static_info.h"

namespace dismantle::test {

Mesh boxMesh(const Vec3& lo, const Vec3& hi);
Mesh tetraMesh(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);  // any orientation
// Square frame (a plate or nut with a square hole): |x|,|y| <= outer minus |x|,|y| < inner, z in [z0, z1].
Mesh squareFrameMesh(double outer, double inner, double z0, double z1);
// Closed box with a closed box-shaped cavity (two shells: the inner one faces inwards).
Mesh hollowBoxMesh(const Vec3& lo, const Vec3& hi, const Vec3& innerLo, const Vec3& innerHi);
// T-shaped prism in the x–z plane, extruded over y in [−w, w]: shank |x| <= w, z in [z0, z1];
// head |x| <= headHalf, z in [z1, z1 + headH].
Mesh tPrismMesh(double w, double z0, double z1, double headHalf, double headH);
// L-shaped prism: the profile (0,0),(2,0),(2,1),(1,1),(1,2),(0,2) scaled by s in x/y, height h in z.
Mesh lPrismMesh(double s, double h);

struct SceneSpec {
  std::vector<RawPart> parts;
  std::vector<bool> fixed;
};

// Builds the assembly and a StaticInfo ready for the blocking stage: shrunk shapes = the group
// shapes (no shrinking), L, Δ, fixed flags, actions: ±x, ±y, ±z singular and the 24 world duals,
// plus `extra` (unit) directions as singular actions and duals (extra[i], perpendicular[i]) both
// ways.
struct PreparedScene {
  Assembly as;
  StaticInfo info;
};
PreparedScene prepareScene(const SceneSpec& spec, int res, double fovDeg, int stops,
                           const std::vector<Vec3>& extra = {}, const std::vector<Vec3>& perpendicular = {});

// A random scene of 2..maxParts closed parts separated by positive gaps: either axis-aligned
// boxes / L-prisms packed tightly (gaps 0.02..0.2) or rotated boxes / tetrahedra whose bounding
// spheres are apart. Part 0 is sometimes fixed.
SceneSpec randomScene(std::mt19937_64& rng, int maxParts);

}  // namespace dismantle::test
