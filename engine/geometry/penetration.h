#pragma once
// How deep one solid passes into another along a translational path (SPEC §3.2: a plan step's
// interference, measured on the original meshes). The depth of a point in a closed solid is its
// distance to the surface when it is inside, 0 outside. The penetration of a motion is the largest
// depth, over the whole motion, of the feature points of either mesh (its vertices, and points
// along its edges at most `spacing` apart) in the other solid.
//
// Each feature point's trajectory is cut where it meets the other surface; pieces that stay
// outside (or slide on the surface: resting and sliding contacts) are skipped after a check of
// their ends and middle. Pieces inside are walked: signed distance is 1-Lipschitz, so after a
// sample of value v with best-so-far b, nothing on the next b + step − v of travel can exceed
// b + step (sphere tracing). Depths within rounding of the surface (1e-9 of the boxes) are 0. The result is therefore at most `step` below the
// largest depth over the sampled points (and at most step + spacing/2 below the supremum over all
// edge points), and never above the true supremum: every value it returns is a depth some point
// really reaches. Deep walks are coarser: the step grows to 1/16 of the depth found, so a large
// depth is within 6% (e.g. 5 mm to 0.31). Meshes that do not bound a volume (open, non-manifold, misoriented) have no
// inside; points are never inside them.
#include <limits>
#include <memory>
#include <vector>

#include "engine/geometry/bvh.h"
#include "engine/geometry/mesh.h"
#include "engine/geometry/point_in_solid.h"

namespace dismantle {

// A mesh prepared for signed-distance queries in its own frame, with its feature points.
class DepthSolid {
 public:
  DepthSolid(Mesh mesh, double spacing);
  DepthSolid(const DepthSolid&) = delete;
  DepthSolid& operator=(const DepthSolid&) = delete;

  bool closed() const { return closed_; }
  const Aabb& box() const { return box_; }
  const Mesh& mesh() const { return *mesh_; }
  // Vertices, then points along every edge at most `spacing` apart (ends excluded).
  const std::vector<Vec3>& featurePoints() const { return points_; }
  // > 0: inside, at that distance from the surface; <= 0: outside (or open), minus the distance.
  // Points within rounding (1e-9 of the box) of the surface are taken as on it (−distance).
  double signedDistance(const Vec3& p) const;
  double distance(const Vec3& p) const;  // to the surface, unsigned
  // Parameters t in [0,1] at which the segment a→b meets a triangle it is not parallel to,
  // appended to ts (with a little slack, so a crossing at an edge or vertex is never missed).
  // Between two consecutive ones the segment stays inside or stays outside (or on the surface).
  void segmentEvents(const Vec3& a, const Vec3& b, std::vector<double>& ts) const;

 private:
  std::unique_ptr<Mesh> mesh_;  // stable address: the inside test keeps a reference
  std::unique_ptr<SolidInsideTest> inside_;
  Bvh bvh_;
  Aabb box_;
  bool closed_ = false;
  std::vector<Vec3> points_;
};

// A motion as translations done one after another; the last continues to infinity.
struct PenetrationQuery {
  const DepthSolid* moving = nullptr;
  Vec3 movingOffset = Vec3::Zero();  // world = moving frame + movingOffset at the start
  const DepthSolid* still = nullptr;
  Vec3 stillOffset = Vec3::Zero();
  std::vector<Vec3> legs;
  bool toInfinity = true;  // the last leg continues to infinity (else every leg is finite)
  double step = 0;  // precision of the walk along each trajectory (> 0); 1/16 of the depth when larger
  // Stop as soon as a depth above this is found (then the result is some depth above it, not the
  // largest): for feasibility tests that only ask "more than τ?".
  double stopAbove = std::numeric_limits<double>::infinity();
};

// The penetration of the motion, as described above. `floor`: a value the caller already has
// (from other pairs); walks skip faster with it, and the result is max(floor, this pair's depth)
// to the same precision. Thread-safe (parallel over feature points).
double maxPenetration(const PenetrationQuery& q, double floor = 0);

// The finite part of a path that matters against a box: the legs, with the last one cut where the
// moving box has passed `still` for good (zero length when it never meets it on the last leg).
std::vector<Vec3> clipPathToBox(const Aabb& movingBox, const std::vector<Vec3>& legs, const Aabb& still);

// Slow, obviously-right reference for tests: every feature point, uniform steps of `step` along
// the clipped path plus its corners, brute-force winding number and distance to every triangle.
double maxPenetrationBruteForce(const PenetrationQuery& q);

}  // namespace dismantle
