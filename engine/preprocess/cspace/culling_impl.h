#pragma once
// Li & McMains culling rules for the primitives of C(A,B) = B ⊕ (−A) (§4.1.5.1), as exact
// predicates (DISMANTLE_HD, plain doubles). A rule only ever removes a candidate when an exact
// sign proves it cannot contribute to the boundary of C, so culling never opens a hole.
//
// Our C is X ⊕ Y with X = B and Y = −A. Negating A flips its outward normals and its edge
// vectors; the rules below are written directly in A's own coordinates with those flips applied.
#include "engine/geometry/predicates_impl.h"

// Surfaces (a mesh that is open or non-manifold, so it bounds no solid): rule 3 and the one-sided
// rule 1 need a solid and are not used. What still holds is that a primitive whose contact is a
// *crossing* never reaches the boundary of C = {x : (A + x) meets B}: if vertex a has neighbours
// strictly on both sides of face f's plane, or the faces at two edges are not separated by the
// plane through both edges (rule 2 fails), every small translation keeps A and B intersecting, so
// the primitive's relative interior is interior to C. A boundary point of C lying only on the
// relative boundaries of such primitives would make ∂C one-dimensional near it, which a closed set
// with interior cannot be; so ∂C stays covered by the kept primitives and every ray from outside C
// meets them first where it meets C first. Edges with one face (or more than two) use the faces
// they have: a single crossing page is already proof. (Tested against the unculled set on open and
// non-manifold scenes, culling_test.cpp.)

namespace dismantle::cspace {

// Rule 1 for face(B) ⊕ vertex(−A): the face (b0,b1,b2) with outward normal
// nB = orientB·(b1−b0)×(b2−b0) can contribute only if A lies locally on nB's side of its vertex a:
// nB·(a_i − a) >= 0 for every neighbour a_i of a (the rule's n·e <= 0 with e = −(a_i − a)).
DISMANTLE_HD inline bool faceVertexMayContribute(const double* b0, const double* b1, const double* b2,
                                                 int orientB, const double* a, const double* const* nbrs,
                                                 int nbrCount) {
  for (int i = 0; i < nbrCount; ++i)
    if (orientB * pred::diffDet3Sign(b0, b1, b0, b2, a, nbrs[i]) < 0) return false;
  return true;
}

// Rule 1 for vertex(B) ⊕ face(−A): −A's face has outward normal −nA, nA = orientA·(a1−a0)×(a2−a0);
// it can contribute only if (−nA)·(b_i − b) <= 0, i.e. nA·(b_i − b) >= 0, for every neighbour b_i.
DISMANTLE_HD inline bool vertexFaceMayContribute(const double* a0, const double* a1, const double* a2,
                                                 int orientA, const double* b, const double* const* nbrs,
                                                 int nbrCount) {
  for (int i = 0; i < nbrCount; ++i)
    if (orientA * pred::diffDet3Sign(a0, a1, a0, a2, b, nbrs[i]) < 0) return false;
  return true;
}

// Rule 2 for edge(B) ⊕ edge(−A): with c = eA × eB, the vectors pointing away from each edge into
// its two faces (wB − b0 for B; −(wA − a0) for −A) must all lie on one side of c (zeros allowed).
// Rule 3 (reflex edges never contribute) is applied by the caller from the edge flags.
DISMANTLE_HD inline bool edgeEdgeMayContribute(const double* a0, const double* a1, const double* wa0,
                                               const double* wa1, const double* b0, const double* b1,
                                               const double* wb0, const double* wb1) {
  // det[eA, eB, w] = (eA × eB)·w
  const int s0 = pred::diffDet3Sign(a0, a1, b0, b1, b0, wb0);
  const int s1 = pred::diffDet3Sign(a0, a1, b0, b1, b0, wb1);
  const int s2 = -pred::diffDet3Sign(a0, a1, b0, b1, a0, wa0);
  const int s3 = -pred::diffDet3Sign(a0, a1, b0, b1, a0, wa1);
  const bool allLe = s0 <= 0 && s1 <= 0 && s2 <= 0 && s3 <= 0;
  const bool allGe = s0 >= 0 && s1 >= 0 && s2 >= 0 && s3 >= 0;
  return allLe || allGe;
}

}  // namespace dismantle::cspace
