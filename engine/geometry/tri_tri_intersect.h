#pragma once
// Intersection tests for closed triangles and segments, from orientation signs (double precision;
// touching counts as intersecting). Used for "no new self-intersections" (§3.3.4) and for the
// zero case of the triangle distance.
#include "engine/geometry/triangle_distance.h"

namespace dismantle {

// Signed volume (six times the tetrahedron's): > 0 when d lies on the side of plane abc that
// (b−a)×(c−a) points to.
double orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Does the closed segment pq meet the closed triangle abc?
bool segmentIntersectsTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c);

// Are all vertices of B strictly on one side of A's plane (with the same tolerance as the tests
// below)? Then A and B do not meet.
bool strictlyAbovePlane(const TriangleVerts& A, const TriangleVerts& B);

// Do the closed triangles meet (including touching in a point)?
bool trianglesIntersect(const TriangleVerts& A, const TriangleVerts& B);

// Two triangles F = (s, f1, f2) and G = (s, g1, g2) that share exactly the vertex s: do they meet
// anywhere but in s? (Mesh shrinking checks that a move did not fold a vertex star.)
bool starPairIntersects(const Vec3& s, const Vec3& f1, const Vec3& f2, const Vec3& g1, const Vec3& g2);

}  // namespace dismantle
