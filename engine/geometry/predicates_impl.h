#pragma once
// Exact signs of small polynomial predicates on doubles (robust orientation tests, §4.1.5.1):
// a filtered double evaluation with a proven error bound, and a fallback to exact floating-point
// expansion arithmetic (Shewchuk's non-overlapping expansions, written from the paper's ideas).
// Header-only and DISMANTLE_HD so that the CUDA backend evaluates bit-identical predicates.
//
// Requirements on the build: IEEE double, round-to-nearest, no fused multiply-add contraction of
// these expressions (g++ on x86-64 without -mfma does not contract; nvcc needs --fmad=false) and
// no -ffast-math. The split-based two-product below does not use fma on purpose.
#include "engine/core/hd.h"

namespace dismantle::pred {

constexpr double kEps = 1.1102230246251565e-16;  // 2^-53, unit roundoff
// Below this a filtered bound could be spoiled by underflow: go exact.
constexpr double kTiny = 1e-250;

// --- error-free transformations -------------------------------------------------------------
DISMANTLE_HD inline void twoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

DISMANTLE_HD inline void splitDouble(double a, double& hi, double& lo) {
  const double c = 134217729.0 * a;  // 2^27 + 1
  const double big = c - a;
  hi = c - big;
  lo = a - hi;
}

DISMANTLE_HD inline void twoProduct(double a, double b, double& x, double& y) {
  x = a * b;
  double ahi, alo, bhi, blo;
  splitDouble(a, ahi, alo);
  splitDouble(b, bhi, blo);
  const double e1 = x - ahi * bhi;
  const double e2 = e1 - alo * bhi;
  const double e3 = e2 - ahi * blo;
  y = alo * blo - e3;
}

// --- expansions: sum of non-overlapping doubles, increasing magnitude, zeros eliminated --------
template <int N>
struct Expansion {
  double v[N];
  int n = 0;
  // Copies only the n live terms (the capacity can be thousands of doubles).
  DISMANTLE_HD Expansion() {}
  DISMANTLE_HD Expansion(const Expansion& o) : n(o.n) {
    for (int i = 0; i < n; ++i) v[i] = o.v[i];
  }
  DISMANTLE_HD Expansion& operator=(const Expansion& o) {
    n = o.n;
    for (int i = 0; i < n; ++i) v[i] = o.v[i];
    return *this;
  }
  DISMANTLE_HD int sign() const { return n == 0 ? 0 : (v[n - 1] > 0 ? 1 : (v[n - 1] < 0 ? -1 : 0)); }
};

DISMANTLE_HD inline Expansion<1> single(double a) {
  Expansion<1> e;
  e.n = 0;
  if (a != 0) e.v[e.n++] = a;
  return e;
}

// h = e + b (Shewchuk's grow-expansion with zero elimination). h may alias nothing.
template <int N, int M>
DISMANTLE_HD inline void growInto(const Expansion<N>& e, double b, Expansion<M>& h) {
  double q = b;
  h.n = 0;
  for (int i = 0; i < e.n; ++i) {
    double sum, err;
    twoSum(q, e.v[i], sum, err);
    q = sum;
    if (err != 0) h.v[h.n++] = err;
  }
  if (q != 0) h.v[h.n++] = q;
}

template <int N1, int N2>
DISMANTLE_HD inline Expansion<N1 + N2> add(const Expansion<N1>& e, const Expansion<N2>& f) {
  Expansion<N1 + N2> a, b;
  a.n = e.n;
  for (int i = 0; i < e.n; ++i) a.v[i] = e.v[i];
  Expansion<N1 + N2>* cur = &a;
  Expansion<N1 + N2>* nxt = &b;
  for (int j = 0; j < f.n; ++j) {
    growInto(*cur, f.v[j], *nxt);
    Expansion<N1 + N2>* t = cur;
    cur = nxt;
    nxt = t;
  }
  return *cur;
}

template <int N>
DISMANTLE_HD inline Expansion<N> negate(const Expansion<N>& e) {
  Expansion<N> r;
  r.n = e.n;
  for (int i = 0; i < e.n; ++i) r.v[i] = -e.v[i];
  return r;
}

template <int N1, int N2>
DISMANTLE_HD inline Expansion<N1 + N2> sub(const Expansion<N1>& e, const Expansion<N2>& f) {
  return add(e, negate(f));
}

// h = e * b (scale-expansion with zero elimination).
template <int N>
DISMANTLE_HD inline Expansion<2 * N> scale(const Expansion<N>& e, double b) {
  Expansion<2 * N> h;
  h.n = 0;
  if (e.n == 0 || b == 0) return h;
  double q, hh;
  twoProduct(e.v[0], b, q, hh);
  if (hh != 0) h.v[h.n++] = hh;
  for (int i = 1; i < e.n; ++i) {
    double p1, p0, sum;
    twoProduct(e.v[i], b, p1, p0);
    twoSum(q, p0, sum, hh);
    if (hh != 0) h.v[h.n++] = hh;
    // fast two-sum: |p1| >= |sum| holds for non-overlapping input (Shewchuk, Thm. 19)
    q = p1 + sum;
    hh = sum - (q - p1);
    if (hh != 0) h.v[h.n++] = hh;
  }
  if (q != 0) h.v[h.n++] = q;
  return h;
}

template <int N1, int N2>
DISMANTLE_HD inline Expansion<2 * N1 * N2> mul(const Expansion<N1>& e, const Expansion<N2>& f) {
  Expansion<2 * N1 * N2> acc, tmp;
  acc.n = 0;
  for (int j = 0; j < f.n; ++j) {
    const Expansion<2 * N1> part = scale(e, f.v[j]);
    // acc += part, grown term by term (sizes stay within capacity: sum of parts <= 2*N1*N2)
    Expansion<2 * N1 * N2>* cur = &acc;
    Expansion<2 * N1 * N2>* nxt = &tmp;
    for (int i = 0; i < part.n; ++i) {
      growInto(*cur, part.v[i], *nxt);
      Expansion<2 * N1 * N2>* t = cur;
      cur = nxt;
      nxt = t;
    }
    if (cur != &acc) acc = *cur;
  }
  return acc;
}

// A 3-vector whose coordinates are expansions.
template <int K>
struct ExpVec3 {
  Expansion<K> c[3];
};

// Exact sign of det[u, v, w] (= u · (v × w)).
template <int K1, int K2, int K3>
DISMANTLE_HD inline int exactDet3Sign(const ExpVec3<K1>& u, const ExpVec3<K2>& v, const ExpVec3<K3>& w) {
  const auto m0 = sub(mul(v.c[1], w.c[2]), mul(v.c[2], w.c[1]));
  const auto m1 = sub(mul(v.c[2], w.c[0]), mul(v.c[0], w.c[2]));
  const auto m2 = sub(mul(v.c[0], w.c[1]), mul(v.c[1], w.c[0]));
  const auto d = add(add(mul(u.c[0], m0), mul(u.c[1], m1)), mul(u.c[2], m2));
  return d.sign();
}

// Exact sign of u_a·v_b − u_b·v_a (2D cross product in coordinates a, b).
template <int K1, int K2>
DISMANTLE_HD inline int exactCross2Sign(const ExpVec3<K1>& u, const ExpVec3<K2>& v, int a, int b) {
  return sub(mul(u.c[a], v.c[b]), mul(u.c[b], v.c[a])).sign();
}

// Exact sign of u_a·v_a + u_b·v_b (2D dot product in coordinates a, b).
template <int K1, int K2>
DISMANTLE_HD inline int exactDot2Sign(const ExpVec3<K1>& u, const ExpVec3<K2>& v, int a, int b) {
  return add(mul(u.c[a], v.c[a]), mul(u.c[b], v.c[b])).sign();
}

DISMANTLE_HD inline ExpVec3<1> expVec(const double* a) {
  ExpVec3<1> r;
  for (int i = 0; i < 3; ++i) r.c[i] = single(a[i]);
  return r;
}

// Exact a − b.
DISMANTLE_HD inline ExpVec3<2> expDiff(const double* a, const double* b) {
  ExpVec3<2> r;
  for (int i = 0; i < 3; ++i) r.c[i] = sub(single(a[i]), single(b[i]));
  return r;
}

// --- filtered predicates on plain doubles -------------------------------------------------------
DISMANTLE_HD inline double absd(double x) { return x < 0 ? -x : x; }

DISMANTLE_HD inline double det3(const double* u, const double* v, const double* w) {
  return u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) +
         u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// Permanent of the absolute values: the magnitude that bounds det3's rounding error.
DISMANTLE_HD inline double perm3(const double* u, const double* v, const double* w) {
  return u[0] * (v[1] * w[2] + v[2] * w[1]) + u[1] * (v[2] * w[0] + v[0] * w[2]) +
         u[2] * (v[0] * w[1] + v[1] * w[0]);
}

// Sign of det[a1 − a0, b1 − b0, c1 − c0] for double points (rounded differences, then det3:
// the structure of Shewchuk's orient3d, whose bound (7 + 56ε)ε·permanent we round up to 12ε).
DISMANTLE_HD inline int diffDet3Sign(const double* a0, const double* a1, const double* b0,
                                     const double* b1, const double* c0, const double* c1) {
  double u[3], v[3], w[3], mu[3], mv[3], mw[3];
  for (int i = 0; i < 3; ++i) {
    u[i] = a1[i] - a0[i];
    v[i] = b1[i] - b0[i];
    w[i] = c1[i] - c0[i];
    mu[i] = absd(u[i]);
    mv[i] = absd(v[i]);
    mw[i] = absd(w[i]);
  }
  const double d = det3(u, v, w);
  const double p = perm3(mu, mv, mw);
  const double bound = 12.0 * kEps * p;
  if (p > kTiny) {
    if (d > bound) return 1;
    if (d < -bound) return -1;
  }
  return exactDet3Sign(expDiff(a1, a0), expDiff(b1, b0), expDiff(c1, c0));
}

}  // namespace dismantle::pred
