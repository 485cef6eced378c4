#pragma once
// Contact or overlap at the start of a dual chain's primary motion (SPEC §3.7, thesis §3.3.5.3).
//
// The C-space walks only see C(A,B)'s primitives. A primary segment {o + t·p : 0 < t <= kΔ}
// that starts inside C (the shrunk parts already overlap), or on its boundary heading inwards
// (they touch and p pushes A into B), meets no primitive until it LEAVES C, so the walk answers
// the exit stop: a false "A may travel that far". The singular masks and the secondary stops do
// not have this problem (an open ray from inside a closed obstacle always meets its boundary);
// only the bounded primary needs the start counted: t* = 0 there, so f = max(1, ⌈t*/Δ⌉) = 1.
//
// Why one point decides: if the walk's answer is not stop 1, the segment (0, Δ] meets no
// primitive, and since every boundary point of C lies on a kept primitive (culling never drops
// one), the whole segment is inside C or outside it. The representative point x = o + (Δ/2)·p is
// then tested directly on the shrunk meshes, with SPEC §3.6's meaning of overlap: the surfaces
// meet, or — only where both meshes bound a volume (closed, oriented: MeshTopology::cullable) —
// one contains the other. Both backends run this same host code on the walk's answer, so their
// relations stay bit-identical.
#include <memory>
#include <vector>

#include "engine/geometry/bvh.h"
#include "engine/geometry/mesh.h"
#include "engine/geometry/point_in_solid.h"
#include "engine/preprocess/cspace/mesh_topology.h"

namespace dismantle::cspace {

// The shrunk group representatives (the C-space's own welded vertices and triangles), prepared
// once per blocking stage for overlap queries at a translation. Thread-safe after construction.
class OverlapShapes {
 public:
  explicit OverlapShapes(const std::vector<MeshTopology>& topology);

  // A (group ga) translated by x, against B (group gb), both in their group frames: the closed
  // surfaces meet, or both are solids and one contains the other.
  bool overlapsAt(int ga, int gb, const Vec3& x) const;

  // False only if overlapsAt(ga, gb, y) is false for every y with |y − x| <= r: the surfaces are
  // more than r apart and neither solid contains the other. (A cheap gate for a whole part pair.)
  bool mayOverlapNear(int ga, int gb, const Vec3& x, double r) const;

 private:
  struct Group {
    Mesh mesh;
    Bvh bvh;
    std::unique_ptr<SolidInsideTest> inside;  // only for solids
    Aabb box;
  };
  // Some triangle of A (moved by x) within distance r of some triangle of B (r = 0: they meet).
  bool surfacesWithin(const Group& a, const Group& b, const Vec3& x, double r) const;
  bool containsEither(const Group& a, const Group& b, const Vec3& x) const;

  std::vector<std::unique_ptr<Group>> groups_;
};

// The primary blockers' start check for one ordered part pair (A moving from o = t_A − t_B): the
// walk's first blocked stop, corrected to 1 where the primary starts in contact or overlap.
// Remembers its answers per primary direction (the 48 duals share a dozen primaries).
class PrimaryStartCheck {
 public:
  PrimaryStartCheck(const OverlapShapes& shapes, int groupA, int groupB, const double* o, double delta);
  // walked: the walk's answer for the segment along p (1..lastStop, or −1 for none).
  int firstBlockedStop(int walked, const double* p);

 private:
  const OverlapShapes& shapes_;
  int ga_, gb_;
  Vec3 o_;
  double delta_;
  int near_ = -1;  // −1 not known yet, else mayOverlapNear(o, Δ)
  struct Known {
    Vec3 p;
    bool overlap;
  };
  std::vector<Known> known_;
};

}  // namespace dismantle::cspace
