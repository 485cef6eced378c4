#pragma once
// Slow, obviously-right geometric checks for the sample tests: closedness and orientation of a
// mesh, inside tests by winding number, and volume overlap of two solids (touching allowed).
#include <string>

#include "engine/assembly/assembly.h"

namespace dismantle::testing {

// Empty when every directed edge appears exactly once and its reverse exactly once (closed,
// consistently oriented 2-manifold edges), no triangle is degenerate and the signed volume is
// positive (outward); otherwise a description of the first problem.
std::string closedOrientedProblem(const Mesh& m);

// Generalized winding number of the closed mesh m around point p (1 inside, 0 outside).
double windingNumber(const Mesh& m, const Vec3& p);

// True when the solids a and b (closed meshes in world coordinates) share volume deeper than
// tol: an edge of one crosses a face of the other with both ends more than tol from the face's
// plane and the crossing more than tol inside the face, or a random point inside a lies inside b
// (samples points per direction). Coincident faces and sliding contact are not overlap.
bool solidsOverlap(const Mesh& a, const Mesh& b, double tol, int samples = 64);

// Every pair of distinct parts whose boxes meet; returns "i:name j:name" of the first
// overlapping pair, or empty.
std::string firstOverlap(const Assembly& as, double tol, int samples = 64);

// Moves part `part` along direction d in steps of `step` up to distance `far` and reports the
// first other part it overlaps (name), or empty if the whole motion is free. Parts in `gone`
// are ignored (already removed).
std::string firstBlocker(const Assembly& as, int part, const Vec3& d, double step, double far,
                         const std::vector<int>& gone = {}, const Vec3& start = Vec3::Zero());

// The same for a set of parts moved together (a fused partition).
std::string firstBlockerOfSet(const Assembly& as, const std::vector<int>& moving, const Vec3& d, double step, double far,
                              const std::vector<int>& gone = {}, const Vec3& start = Vec3::Zero());

// By name: the first part that blocks `part` moving along d (steps of `step` up to the
// assembly's diameter) after an optional first translation `start`; "" when free. Parts in
// `gone` count as removed. Throws std::invalid_argument for an unknown name.
std::string blockerOf(const Assembly& as, const std::string& part, const Vec3& d, const std::vector<std::string>& gone = {},
                      const Vec3& start = Vec3::Zero(), double step = 1.0);

}  // namespace dismantle::testing
