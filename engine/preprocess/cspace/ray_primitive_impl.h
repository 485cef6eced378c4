#pragma once
// Exact ray tests against one C-space primitive (§3.3.5.1, §4.1.5.2), shared by the CPU reference
// and the CUDA backend (DISMANTLE_HD, plain doubles only).
//
// A primitive is a closed triangle of C(A,B) = B ⊕ (−A) whose vertices are b_i − a_i (b_i a vertex
// of B's shrunk representative, a_i one of A's, both in their group frames). A parallelogram
// edge(B) ⊕ edge(−A) is stored as two such triangles sharing a diagonal.
//
// "Hit" (the definition every backend and the test oracle share): the OPEN ray
// {r + t·d : t > 0} meets the CLOSED triangle. The ray origin r = o + T·p is an exact point
// (o, p, T doubles; it is never rounded), so dual stops o + kΔ·p are evaluated where they are.
// Every decision is an exact sign: a filtered double evaluation with an error bound, and exact
// expansion arithmetic when the filter cannot decide. Because all primitives are closed and all
// signs exact, rays through shared edges or vertices hit both neighbours: nothing leaks.
#include "engine/geometry/predicates_impl.h"

namespace dismantle::cspace {

// The exact point o + T·p.
struct RayOrigin {
  double o[3];
  double T;
  double p[3];
};

// A C-space triangle: vertices b[i] − a[i]; dropAxis is a coordinate in which its normal is
// exactly non-zero (so projecting it away is injective on the triangle's plane).
struct TriPoints {
  const double* b[3];
  const double* a[3];
  int dropAxis;
};

// Stop k of a dual chain lies at distance k·Δ (rounded once; every backend uses this).
DISMANTLE_HD inline double stopDistance(int k, double delta) { return static_cast<double>(k) * delta; }

// The answer of a filtered test (Eval::FilterOnly) that could not be decided without exact
// arithmetic; the caller asks the exact test instead.
constexpr int kUndecided = 2;

namespace detail {

// What a test does when a sign's error-bounded double evaluation cannot decide it: Exact
// evaluates the sign with expansion arithmetic (the reference, every backend's final word);
// FilterOnly gives up and the test answers kUndecided. Otherwise both run the same code, so a
// decided FilterOnly answer is the exact one. FilterOnly needs no expansion temporaries, which
// is what lets the CUDA kernels run lean (the exact frames are ~120 KB per thread).
enum class Eval { Exact, FilterOnly };

// Filtered data of P_i = b_i − a_i − r (rounded) and M_i, a bound on |P_i| per coordinate.
struct RelTri {
  double P[3][3];
  double M[3][3];
  bool haveExact = false;
  bool undecided = false;  // FilterOnly: some sign was not decided (the answer is kUndecided)
  pred::ExpVec3<5> E[3];
};

DISMANTLE_HD inline void relPoint(const double* b, const double* a, const RayOrigin& r, double* P,
                                  double* M) {
  for (int c = 0; c < 3; ++c) {
    const double tp = r.T * r.p[c];
    P[c] = ((b[c] - a[c]) - r.o[c]) - tp;
    M[c] = pred::absd(b[c]) + pred::absd(a[c]) + pred::absd(r.o[c]) + pred::absd(tp);
  }
}

DISMANTLE_HD inline pred::ExpVec3<5> exactRelPoint(const double* b, const double* a, const RayOrigin& r) {
  using namespace pred;
  ExpVec3<5> e;
  for (int c = 0; c < 3; ++c) {
    double hi, lo;
    twoProduct(r.T, r.p[c], hi, lo);
    Expansion<2> tp;
    tp.n = 0;
    if (lo != 0) tp.v[tp.n++] = lo;
    if (hi != 0) tp.v[tp.n++] = hi;
    const Expansion<3> bao = sub(sub(single(b[c]), single(a[c])), single(r.o[c]));
    const Expansion<5> full = sub(bao, tp);
    e.c[c] = full;
  }
  return e;
}

DISMANTLE_HD inline void ensureExact(RelTri& rt, const TriPoints& t, const RayOrigin& r) {
  if (rt.haveExact) return;
  for (int i = 0; i < 3; ++i) rt.E[i] = exactRelPoint(t.b[i], t.a[i], r);
  rt.haveExact = true;
}

// 2 = the filter cannot decide.
DISMANTLE_HD inline int filtered(double value, double bound, double magnitude) {
  if (!(magnitude > pred::kTiny)) return magnitude == 0 ? 0 : 2;
  if (value > bound) return 1;
  if (value < -bound) return -1;
  return 2;
}

// sign det[P_i, P_j, d]
template <Eval E>
DISMANTLE_HD inline int signPPd(RelTri& rt, const TriPoints& t, const RayOrigin& r, int i, int j,
                                const double* d) {
  using namespace pred;
  const double ad[3] = {absd(d[0]), absd(d[1]), absd(d[2])};
  const double m = perm3(rt.M[i], rt.M[j], ad);
  const int s = filtered(det3(rt.P[i], rt.P[j], d), 20.0 * kEps * m, m);
  if (s != 2) return s;
  if constexpr (E == Eval::FilterOnly) {
    rt.undecided = true;
    return 0;  // any sign: the answer is kUndecided whatever the control flow does
  } else {
    ensureExact(rt, t, r);
    return exactDet3Sign(rt.E[i], rt.E[j], expVec(d));
  }
}

// sign det[P_0, P_1, P_2]
template <Eval E>
DISMANTLE_HD inline int signPPP(RelTri& rt, const TriPoints& t, const RayOrigin& r) {
  using namespace pred;
  const double m = perm3(rt.M[0], rt.M[1], rt.M[2]);
  const int s = filtered(det3(rt.P[0], rt.P[1], rt.P[2]), 26.0 * kEps * m, m);
  if (s != 2) return s;
  if constexpr (E == Eval::FilterOnly) {
    rt.undecided = true;
    return 0;  // any sign: the answer is kUndecided whatever the control flow does
  } else {
    ensureExact(rt, t, r);
    return exactDet3Sign(rt.E[0], rt.E[1], rt.E[2]);
  }
}

// 2D (coordinates ka, kb) sign of cross(P_i, P_j).
template <Eval E>
DISMANTLE_HD inline int signCrossPP(RelTri& rt, const TriPoints& t, const RayOrigin& r, int i, int j,
                                    int ka, int kb) {
  using namespace pred;
  const double v = rt.P[i][ka] * rt.P[j][kb] - rt.P[i][kb] * rt.P[j][ka];
  const double m = rt.M[i][ka] * rt.M[j][kb] + rt.M[i][kb] * rt.M[j][ka];
  const int s = filtered(v, 14.0 * kEps * m, m);
  if (s != 2) return s;
  if constexpr (E == Eval::FilterOnly) {
    rt.undecided = true;
    return 0;  // any sign: the answer is kUndecided whatever the control flow does
  } else {
    ensureExact(rt, t, r);
    return exactCross2Sign(rt.E[i], rt.E[j], ka, kb);
  }
}

// 2D sign of cross(d, P_i).
template <Eval E>
DISMANTLE_HD inline int signCrossDP(RelTri& rt, const TriPoints& t, const RayOrigin& r, const double* d,
                                    int i, int ka, int kb) {
  using namespace pred;
  const double v = d[ka] * rt.P[i][kb] - d[kb] * rt.P[i][ka];
  const double m = absd(d[ka]) * rt.M[i][kb] + absd(d[kb]) * rt.M[i][ka];
  const int s = filtered(v, 8.0 * kEps * m, m);
  if (s != 2) return s;
  if constexpr (E == Eval::FilterOnly) {
    rt.undecided = true;
    return 0;  // any sign: the answer is kUndecided whatever the control flow does
  } else {
    ensureExact(rt, t, r);
    return exactCross2Sign(expVec(d), rt.E[i], ka, kb);
  }
}

// 2D sign of dot(P_i, d).
template <Eval E>
DISMANTLE_HD inline int signDotPD(RelTri& rt, const TriPoints& t, const RayOrigin& r, const double* d,
                                  int i, int ka, int kb) {
  using namespace pred;
  const double v = rt.P[i][ka] * d[ka] + rt.P[i][kb] * d[kb];
  const double m = rt.M[i][ka] * absd(d[ka]) + rt.M[i][kb] * absd(d[kb]);
  const int s = filtered(v, 8.0 * kEps * m, m);
  if (s != 2) return s;
  if constexpr (E == Eval::FilterOnly) {
    rt.undecided = true;
    return 0;  // any sign: the answer is kUndecided whatever the control flow does
  } else {
    ensureExact(rt, t, r);
    return exactDot2Sign(rt.E[i], expVec(d), ka, kb);
  }
}

// Coplanar case: the ray lies in the triangle's plane. By convexity the open ray meets the
// closed triangle iff it meets one of its closed edges at some t > 0 (an origin inside exits
// through an edge; one outside enters through an edge; one on an edge moving outwards never
// returns). Work in the 2D projection that drops t.dropAxis (injective on the plane).
template <Eval E>
DISMANTLE_HD inline bool coplanarHit(RelTri& rt, const TriPoints& t, const RayOrigin& r, const double* d) {
  const int ka = (t.dropAxis + 1) % 3, kb = (t.dropAxis + 2) % 3;
  int side[3];
  for (int i = 0; i < 3; ++i) side[i] = signCrossDP<E>(rt, t, r, d, i, ka, kb);
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (side[i] == 0 && side[j] == 0) {
      // edge on the ray's line: hit iff one endpoint lies ahead (t > 0)
      if (signDotPD<E>(rt, t, r, d, i, ka, kb) > 0 || signDotPD<E>(rt, t, r, d, j, ka, kb) > 0) return true;
      continue;
    }
    if (side[i] * side[j] > 0) continue;  // both endpoints strictly on one side of the line
    // The line crosses the closed edge at X = t·d with t·cross(d, P_j − P_i) = cross(P_i, P_j);
    // sign cross(d, P_j − P_i) = sign(side_j − side_i), and the sides are opposite or one is 0.
    const int dirSign = side[j] != 0 ? side[j] : -side[i];
    if (signCrossPP<E>(rt, t, r, i, j, ka, kb) * dirSign > 0) return true;
  }
  return false;
}

template <Eval E>
DISMANTLE_HD inline bool openRayHitsTriangleIn(RelTri& rt, const TriPoints& t, const RayOrigin& r, const double* d) {
  for (int i = 0; i < 3; ++i) relPoint(t.b[i], t.a[i], r, rt.P[i], rt.M[i]);
  // Plücker-style side tests: the ray's line passes through the closed triangle iff the three
  // signs det[P_i, P_j, d] agree (zeros allowed); their sum is N·d (N the triangle normal).
  const int s01 = signPPd<E>(rt, t, r, 0, 1, d);
  const int s12 = signPPd<E>(rt, t, r, 1, 2, d);
  if (s01 * s12 < 0) return false;
  const int s20 = signPPd<E>(rt, t, r, 2, 0, d);
  if (s01 * s20 < 0 || s12 * s20 < 0) return false;
  const int sigma = s01 != 0 ? s01 : (s12 != 0 ? s12 : s20);
  if (sigma == 0) return coplanarHit<E>(rt, t, r, d);
  // t = det[P0, P1, P2] / (N·d): ahead iff the signs agree (t = 0 is not on the open ray).
  return signPPP<E>(rt, t, r) == sigma;
}

template <Eval E>
DISMANTLE_HD inline bool pointInClosedTriangleIn(RelTri& rt, const TriPoints& t, const RayOrigin& r) {
  for (int i = 0; i < 3; ++i) relPoint(t.b[i], t.a[i], r, rt.P[i], rt.M[i]);
  if (signPPP<E>(rt, t, r) != 0) return false;  // not on the plane
  const int ka = (t.dropAxis + 1) % 3, kb = (t.dropAxis + 2) % 3;
  const int c0 = signCrossPP<E>(rt, t, r, 0, 1, ka, kb);
  const int c1 = signCrossPP<E>(rt, t, r, 1, 2, ka, kb);
  const int c2 = signCrossPP<E>(rt, t, r, 2, 0, ka, kb);
  return !((c0 > 0 || c1 > 0 || c2 > 0) && (c0 < 0 || c1 < 0 || c2 < 0));
}

// A FilterOnly test's answer: 0 / 1, or kUndecided when some sign was not decided (then the
// control flow may have followed a made-up sign, so neither 0 nor 1 can be trusted).
DISMANTLE_HD inline int filteredAnswer(const RelTri& rt, bool value) { return rt.undecided ? kUndecided : (value ? 1 : 0); }

}  // namespace detail

// The open ray {r + t·d : t > 0} meets the closed triangle t.
DISMANTLE_HD inline bool openRayHitsTriangle(const TriPoints& t, const RayOrigin& r, const double* d) {
  detail::RelTri rt;
  return detail::openRayHitsTriangleIn<detail::Eval::Exact>(rt, t, r, d);
}

// The point r lies in the closed triangle t.
DISMANTLE_HD inline bool pointInClosedTriangle(const TriPoints& t, const RayOrigin& r) {
  detail::RelTri rt;
  return detail::pointInClosedTriangleIn<detail::Eval::Exact>(rt, t, r);
}

// openRayHitsTriangle without exact arithmetic: 0, 1, or kUndecided.
DISMANTLE_HD inline int openRayHitsTriangleFiltered(const TriPoints& t, const RayOrigin& r, const double* d) {
  detail::RelTri rt;
  const bool hit = detail::openRayHitsTriangleIn<detail::Eval::FilterOnly>(rt, t, r, d);
  return detail::filteredAnswer(rt, hit);
}

// pointInClosedTriangle without exact arithmetic: 0, 1, or kUndecided.
DISMANTLE_HD inline int pointInClosedTriangleFiltered(const TriPoints& t, const RayOrigin& r) {
  detail::RelTri rt;
  const bool in = detail::pointInClosedTriangleIn<detail::Eval::FilterOnly>(rt, t, r);
  return detail::filteredAnswer(rt, in);
}

namespace detail {

// The segment's two rays: the open forward ray from o, and the closed backward one from o + T·p.
struct SegmentRays {
  RayOrigin r0, rT;
  double back[3];
  DISMANTLE_HD SegmentRays(const double* o, const double* p, double T) {
    for (int c = 0; c < 3; ++c) {
      r0.o[c] = rT.o[c] = o[c];
      r0.p[c] = rT.p[c] = p[c];
      back[c] = -p[c];
    }
    r0.T = 0;
    rT.T = T;
  }
};

}  // namespace detail

// The segment {o + t·p : 0 < t <= T} meets the closed triangle (used for the primary blocker's
// first blocked stop): the line meets the triangle in a closed interval [t_lo, t_hi]; the open
// forward ray from o says t_hi > 0, the closed backward ray from o + T·p says t_lo <= T.
DISMANTLE_HD inline bool segmentHitsTriangle(const TriPoints& t, const double* o, const double* p, double T) {
  const detail::SegmentRays s(o, p, T);
  if (!openRayHitsTriangle(t, s.r0, p)) return false;
  return openRayHitsTriangle(t, s.rT, s.back) || pointInClosedTriangle(t, s.rT);
}

// segmentHitsTriangle without exact arithmetic: 0, 1, or kUndecided (the same three tests; a
// decided hit of either backward test decides, as the exact || does).
DISMANTLE_HD inline int segmentHitsTriangleFiltered(const TriPoints& t, const double* o, const double* p, double T) {
  const detail::SegmentRays s(o, p, T);
  const int forward = openRayHitsTriangleFiltered(t, s.r0, p);
  if (forward != 1) return forward;
  const int backward = openRayHitsTriangleFiltered(t, s.rT, s.back);
  if (backward == 1) return 1;
  const int on = pointInClosedTriangleFiltered(t, s.rT);
  if (on == 1) return 1;
  return backward == kUndecided || on == kUndecided ? kUndecided : 0;
}

// Rounded ray parameter of the triangle's plane crossing (an ordering hint; never a decision).
DISMANTLE_HD inline double approxHitParameter(const TriPoints& t, const RayOrigin& r, const double* d) {
  double P[3][3], M[3];
  for (int i = 0; i < 3; ++i) detail::relPoint(t.b[i], t.a[i], r, P[i], M);
  const double nd = pred::det3(P[0], P[1], d) + pred::det3(P[1], P[2], d) + pred::det3(P[2], P[0], d);
  if (nd == 0) return 0;
  return pred::det3(P[0], P[1], P[2]) / nd;
}

}  // namespace dismantle::cspace
