#pragma once
// Exact sweeps of placed shrunk meshes that count the start (SPEC §3.6–3.7): the reference the
// dual-chain test checks every primary first blocked stop and secondary stop against.
//
// A motion from a start position hits B iff A already overlaps B there (surfaces meet; for two
// solids also containment, by the generalised winding number) or the exact sweep of sweep.h
// touches B. The sweep starts a hair (η along the motion) past the nominal start: sweep.h counts
// a resting contact as a hit even when the motion leaves it, which the C-space semantics (an
// open ray, t > 0) do not; a contact that pushes inwards shows as an overlap η later. The
// overlap test is brute force over a uniform grid of B's triangle boxes (no BVH, no C-space).
#include <vector>

#include "engine/geometry/mesh.h"
#include "engine/geometry/sweep.h"

namespace dismantle::test {

// A part's shrunk mesh at its place in the world.
struct PlacedShape {
  Mesh mesh;           // group-frame vertices + offset (rounded once)
  bool solid = false;  // closed and consistently oriented (the C-space's cullable flag)
};

PlacedShape placeShape(const Mesh& groupShape, const Vec3& offset, bool solid);

// Do A moved by `shift` and B overlap (SPEC §3.6 meaning)? Brute force.
bool overlapsBruteForce(const PlacedShape& a, const Vec3& shift, const PlacedShape& b);

// Does A, first moved by `start`, then along w (a segment of length |w|, or a ray to infinity),
// hit B, counting contact or overlap at the start? eta: the hair (a length) the sweep starts past
// the start, see above.
bool motionHits(const PlacedShape& a, const Vec3& start, const PlacedShape& b, const Vec3& w, SweepExtent extent,
                double eta);

}  // namespace dismantle::test
