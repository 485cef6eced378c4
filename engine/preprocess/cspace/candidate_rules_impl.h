#pragma once
// What CSpaceObject::build decides for each face–vertex candidate and each kept primitive, written
// once for the CPU reference and the GPU's build (DISMANTLE_HD, plain data): rule 1 in its solid
// and surface forms (§4.1.5.1, culling_impl.h) and the drop axis of a C-space triangle.
//
// kExact = false is the filtered form the device runs (gpu/cuda_cspace_build.cu): a sign the
// error-bounded doubles cannot decide counts as 0, so a rule rejects a candidate only where a
// decided sign proves the exact rule rejects it too. The device therefore keeps a superset of the
// reference's primitives, all of them candidates of the unculled obstacle. Every query answer is
// monotone in the primitive set (any-hit is an "or", a first blocked stop a minimum) and the
// culled and unculled obstacles give the same answers (culling_test.cpp), so a set between them
// gives those answers too: both backends' relations stay identical.
#include <cstdint>

#include "engine/core/hd.h"
#include "engine/geometry/predicates_impl.h"
#include "engine/preprocess/cspace/face_edge_sign.h"

namespace dismantle::cspace {

// Keep face f of X (orientation orientX) against vertex y of Y iff orientX·n·(y_i − y) >= 0 for all
// neighbours y_i = Y's nbr[begin, end) (both rule-1 forms reduce to this, see culling_impl.h).
// Closed solids only.
template <bool kExact = true>
DISMANTLE_HD inline bool rule1Keeps(int orientX, const FaceData& fd, const double* yxyz, const std::uint32_t* nbr,
                                    std::uint32_t begin, std::uint32_t end, std::uint32_t y) {
  const double* yv = yxyz + 3 * static_cast<std::size_t>(y);
  for (std::uint32_t k = begin; k < end; ++k)
    if (orientX * faceEdgeSign<kExact>(fd, yv, yxyz + 3 * static_cast<std::size_t>(nbr[k])) < 0) return false;
  return true;
}

// The rule for surfaces (either mesh open or non-manifold, see culling_impl.h): drop face f of X
// against vertex y of Y only when y has neighbours strictly on both sides of f's plane.
template <bool kExact = true>
DISMANTLE_HD inline bool surfaceRule1Keeps(const FaceData& fd, const double* yxyz, const std::uint32_t* nbr,
                                           std::uint32_t begin, std::uint32_t end, std::uint32_t y) {
  const double* yv = yxyz + 3 * static_cast<std::size_t>(y);
  bool above = false, below = false;
  for (std::uint32_t k = begin; k < end && !(above && below); ++k) {
    const int s = faceEdgeSign<kExact>(fd, yv, yxyz + 3 * static_cast<std::size_t>(nbr[k]));
    above = above || s > 0;
    below = below || s < 0;
  }
  return !(above && below);
}

// Exact choice of a coordinate in which the normal of the C-triangle (b_i − a_i) is non-zero,
// trying the largest rounded components first; -1 when the triangle is degenerate (zero area:
// covered by the closures of its neighbours, never kept). Exact on both backends: a kept
// primitive's drop axis must be one its tests can project along.
DISMANTLE_HD inline int chooseDropAxis(const double* b0, const double* b1, const double* b2, const double* a0,
                                       const double* a1, const double* a2) {
  double d1[3], d2[3], m1[3], m2[3];
  for (int c = 0; c < 3; ++c) {
    d1[c] = (b1[c] - a1[c]) - (b0[c] - a0[c]);
    d2[c] = (b2[c] - a2[c]) - (b0[c] - a0[c]);
    m1[c] = pred::absd(b1[c]) + pred::absd(a1[c]) + pred::absd(b0[c]) + pred::absd(a0[c]);
    m2[c] = pred::absd(b2[c]) + pred::absd(a2[c]) + pred::absd(b0[c]) + pred::absd(a0[c]);
  }
  double n[3];
  for (int c = 0; c < 3; ++c) {
    const int i = (c + 1) % 3, j = (c + 2) % 3;
    n[c] = d1[i] * d2[j] - d1[j] * d2[i];
  }
  // The axes by decreasing |n| (ties keep the lower axis first).
  int order[3] = {0, 1, 2};
  for (int x = 1; x < 3; ++x)
    for (int y = x; y > 0 && pred::absd(n[order[y]]) > pred::absd(n[order[y - 1]]); --y) {
      const int t = order[y];
      order[y] = order[y - 1];
      order[y - 1] = t;
    }
  // An axis the rounded component decides, else its exact sign (the expansions built once).
  pred::ExpVec3<4> e1, e2;
  bool haveExact = false;
  for (int k = 0; k < 3; ++k) {
    const int c = order[k];
    const int i = (c + 1) % 3, j = (c + 2) % 3;
    const double mag = m1[i] * m2[j] + m1[j] * m2[i];
    if (mag > pred::kTiny && pred::absd(n[c]) > 10.0 * pred::kEps * mag) return c;
    if (!haveExact) {
      for (int q = 0; q < 3; ++q) {
        e1.c[q] = pred::sub(pred::sub(pred::single(b1[q]), pred::single(a1[q])),
                            pred::sub(pred::single(b0[q]), pred::single(a0[q])));
        e2.c[q] = pred::sub(pred::sub(pred::single(b2[q]), pred::single(a2[q])),
                            pred::sub(pred::single(b0[q]), pred::single(a0[q])));
      }
      haveExact = true;
    }
    if (pred::exactCross2Sign(e1, e2, i, j) != 0) return c;
  }
  return -1;
}

}  // namespace dismantle::cspace
