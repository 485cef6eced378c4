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


// Sign of c·(w − o) for c = (a1 − a0) × (b1 − b0) given rounded as c with permanent magnitudes cm:
// the filter of diffDet3Sign (same structure, same bound), its exact fallback when undecided
// (kExact) or 0 (the GPU's filtered build: rule 2 then rejects only on decided signs of both kinds,
// a superset of the exact rule's keeps; face_edge_sign.h).
template <bool kExact = true>
DISMANTLE_HD inline int crossDotSign(const double* c, const double* cm, const double* a0, const double* a1,
                                     const double* b0, const double* b1, const double* o, const double* w) {
  double val = 0, mag = 0;
  for (int k = 0; k < 3; ++k) {
    const double e = w[k] - o[k];
    val += c[k] * e;
    mag += cm[k] * pred::absd(e);
  }
  const double bound = 12.0 * pred::kEps * mag;
  if (mag > pred::kTiny) {
    if (val > bound) return 1;
    if (val < -bound) return -1;
  }
  if constexpr (!kExact) return 0;
  else return pred::diffDet3Sign(a0, a1, b0, b1, o, w);
}

// edgeEdgeMayContribute with eA × eB rounded once for its four signs and an early exit when B's
// faces straddle the plane: the same answer for every input (culling_test checks it), about a
// quarter of the work. The surface rules call it for every edge pair (no Gauss-map buckets).
// kExact = false: the filtered form (undecided signs are 0), true wherever the exact form is.
template <bool kExact = true>
DISMANTLE_HD inline bool edgeEdgeMayContributeFast(const double* a0, const double* a1, const double* wa0,
                                                   const double* wa1, const double* b0, const double* b1,
                                                   const double* wb0, const double* wb1) {
  double u[3], v[3], c[3], cm[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = a1[k] - a0[k];
    v[k] = b1[k] - b0[k];
  }
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    c[k] = u[i] * v[j] - u[j] * v[i];
    cm[k] = pred::absd(u[i] * v[j]) + pred::absd(u[j] * v[i]);
  }
  const int s0 = crossDotSign<kExact>(c, cm, a0, a1, b0, b1, b0, wb0);
  const int s1 = crossDotSign<kExact>(c, cm, a0, a1, b0, b1, b0, wb1);
  if (s0 * s1 < 0) return false;
  const int s2 = -crossDotSign<kExact>(c, cm, a0, a1, b0, b1, a0, wa0);
  if ((s0 | s1) != 0 && s2 * (s0 + s1) < 0) return false;
  const int s3 = -crossDotSign<kExact>(c, cm, a0, a1, b0, b1, a0, wa1);
  const bool allLe = s0 <= 0 && s1 <= 0 && s2 <= 0 && s3 <= 0;
  const bool allGe = s0 >= 0 && s1 >= 0 && s2 >= 0 && s3 >= 0;
  return allLe || allGe;
}

}  // namespace dismantle::cspace
