#pragma once
// Bounding-box C-space prefilter (§3.3.5.4, §4.1.5.3): C(box A, box B) is again a box and
// contains C(A,B), so a ray or stop that misses it cannot hit the polyhedral C-space. Boxes are
// padded so that rounding can only make the filter more permissive, never drop a real hit.
// Works in world translations: A moved by v meets B only if v ∈ [B.lo − A.hi, B.hi − A.lo].
#include "engine/core/hd.h"

namespace dismantle::cspace {

struct BoxC {
  double lo[3], hi[3];
};

DISMANTLE_HD inline BoxC boxCSpace(const double* aLo, const double* aHi, const double* bLo, const double* bHi,
                                   double pad) {
  BoxC c;
  for (int k = 0; k < 3; ++k) {
    c.lo[k] = bLo[k] - aHi[k] - pad;
    c.hi[k] = bHi[k] - aLo[k] + pad;
  }
  return c;
}

// The ray {ro + t·d : t >= 0} meets the box (conservative: the box is already padded).
DISMANTLE_HD inline bool boxRayHits(const BoxC& c, const double* ro, const double* d) {
  double tmin = 0, tmax = 1e300;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0) {
      if (ro[k] < c.lo[k] || ro[k] > c.hi[k]) return false;
      continue;
    }
    double t1 = (c.lo[k] - ro[k]) / d[k], t2 = (c.hi[k] - ro[k]) / d[k];
    if (t1 > t2) {
      const double x = t1;
      t1 = t2;
      t2 = x;
    }
    if (t1 > tmin) tmin = t1;
    if (t2 < tmax) tmax = t2;
    if (tmin > tmax) return false;
  }
  return true;
}

// Stops k in [k0, k1] (0 <= k < n) whose secondary ray {kΔ·p + t·s : t >= 0} may meet the box:
// the (u, t) region {u·p + t·s ∈ box, t >= 0, 0 <= u <= (n−1)Δ} is a convex polygon; its u-range
// comes from its vertices (pairwise intersections of the constraint lines), widened by one stop.
// Returns false when no stop can meet the box.
DISMANTLE_HD inline bool boxStopRange(const BoxC& c, const double* p, const double* s, double delta, int n,
                                      double tol, int& k0, int& k1) {
  const double U = (n - 1) * delta;
  // constraints a·u + b·t <= r
  double a[9], b[9], r[9];
  int m = 0;
  for (int k = 0; k < 3; ++k) {
    if (p[k] == 0 && s[k] == 0) {
      if (c.lo[k] > 0 || c.hi[k] < 0) return false;
      continue;
    }
    a[m] = p[k], b[m] = s[k], r[m] = c.hi[k], ++m;
    a[m] = -p[k], b[m] = -s[k], r[m] = -c.lo[k], ++m;
  }
  a[m] = 0, b[m] = -1, r[m] = 0, ++m;
  a[m] = -1, b[m] = 0, r[m] = 0, ++m;
  a[m] = 1, b[m] = 0, r[m] = U, ++m;
  double umin = 1e300, umax = -1e300;
  for (int i = 0; i < m; ++i) {
    for (int j = i + 1; j < m; ++j) {
      const double det = a[i] * b[j] - a[j] * b[i];
      if (det == 0) continue;
      const double u = (r[i] * b[j] - r[j] * b[i]) / det;
      const double t = (a[i] * r[j] - a[j] * r[i]) / det;
      bool ok = true;
      for (int q = 0; q < m && ok; ++q) ok = a[q] * u + b[q] * t <= r[q] + tol;
      if (!ok) continue;
      if (u < umin) umin = u;
      if (u > umax) umax = u;
    }
  }
  if (umin > umax) return false;
  const double lo = umin / delta - 1.0, hi = umax / delta + 1.0;
  k0 = lo <= 0 ? 0 : static_cast<int>(lo);
  k1 = hi >= n - 1 ? n - 1 : static_cast<int>(hi) + 1;
  if (k1 > n - 1) k1 = n - 1;
  return k0 <= k1;
}

}  // namespace dismantle::cspace
