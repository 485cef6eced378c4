#pragma once
// The sign rule 1 asks for (§4.1.5.1, culling_impl.h), n_f·(y_n − y_v) for a face f of one
// representative and an edge (y_v, y_n) of the other's vertex star, with the face's data computed
// once: a cheap filter on the rounded normal, exact shortcuts, the exact predicate when undecided.
// Every answer is the exact sign of det[v1 − v0, v2 − v0, y_n − y_v] (tested against
// pred::diffDet3Sign in tests/engine/blocking/face_edge_sign_test.cpp).
//
// Both are templates over kExact. The exact form (the default, the CPU reference) decides every
// sign; the filtered form (the GPU's C-space build, gpu/cuda_cspace_build.cu) never calls the
// expansion arithmetic and answers 0 where the error bound cannot decide. A rule fed those zeros
// only rejects what a decided sign proves it may reject, so it keeps a superset of the exact
// rule's primitives, and every answer of the obstacle stays the same (cull_rules_impl.h says why).
#include "engine/core/hd.h"
#include "engine/geometry/predicates_impl.h"

namespace dismantle::cspace {

struct FaceData {
  const double* v[3];  // the face's vertices
  double n[3];         // rounded (v1−v0)×(v2−v0)
  double nMag[3];      // permanent magnitudes for the error bound
  // A face whose three vertices share coordinate `axis` exactly (CAD's axis-parallel planes):
  // (v1 − v0) and (v2 − v0) are exactly 0 there, so the exact normal is (0, .., n_axis, .., 0) and
  // n·w has the sign of sign(n_axis)·w_axis, where w_axis = y_n − y_v is exact in sign as a rounded
  // difference. Contacts between such planes make n·w exactly zero for every in-plane neighbour
  // edge, which no filter can decide: those went to the exact expansion (issue 11). −1: none.
  int axis = -1;
  int axisSign = 0;  // the exact sign of n_axis
};

template <bool kExact = true>
DISMANTLE_HD inline FaceData faceData(const double* v0, const double* v1, const double* v2) {
  FaceData d;
  d.v[0] = v0, d.v[1] = v1, d.v[2] = v2;
  double u[3], v[3];
  for (int c = 0; c < 3; ++c) {
    u[c] = v1[c] - v0[c];
    v[c] = v2[c] - v0[c];
  }
  for (int c = 0; c < 3; ++c) {
    const int i = (c + 1) % 3, j = (c + 2) % 3;
    d.n[c] = u[i] * v[j] - u[j] * v[i];
    d.nMag[c] = pred::absd(u[i] * v[j]) + pred::absd(u[j] * v[i]);
  }
  for (int c = 0; c < 3 && d.axis < 0; ++c)
    if (v0[c] == v1[c] && v0[c] == v2[c]) {
      if constexpr (kExact) {
        const double zero[3] = {0, 0, 0};
        double unit[3] = {0, 0, 0};
        unit[c] = 1;
        d.axisSign = pred::diffDet3Sign(v0, v1, v0, v2, zero, unit);  // det[u, v, e_c] = n_c, exactly
      } else if (d.nMag[c] > pred::kTiny && pred::absd(d.n[c]) > 12.0 * pred::kEps * d.nMag[c]) {
        d.axisSign = d.n[c] > 0 ? 1 : -1;  // the rounded n_c's sign where its error bound decides it
      }
      if (d.axisSign != 0) d.axis = c;  // a zero-area (or undecided) face keeps the general path
    }
  return d;
}

// Sign of n_f·(y_n − y_v), unoriented (filtered: 0 where undecided).
template <bool kExact = true>
DISMANTLE_HD inline int faceEdgeSign(const FaceData& fd, const double* yv, const double* yn) {
  if (fd.axis >= 0) {
    const double w = yn[fd.axis] - yv[fd.axis];
    return w > 0 ? fd.axisSign : w < 0 ? -fd.axisSign : 0;
  }
  double val = 0, mag = 0;
  for (int c = 0; c < 3; ++c) {
    const double e = yn[c] - yv[c];
    val += fd.n[c] * e;
    mag += fd.nMag[c] * pred::absd(e);
  }
  const double bound = 12.0 * pred::kEps * mag;
  if (mag > pred::kTiny && val > bound) return 1;
  if (mag > pred::kTiny && val < -bound) return -1;
  if constexpr (!kExact) return 0;
  else return pred::diffDet3Sign(fd.v[0], fd.v[1], fd.v[0], fd.v[2], yv, yn);
}

}  // namespace dismantle::cspace
