#pragma once
// The res×res sample directions of a singular action S(d) (SPEC §3.6, thesis §3.3.5.2 and
// §4.1.5.2): the pixel centres of a square frustum of full angle α around d. Shared by every
// backend (DISMANTLE_HD, plain doubles) so that all of them cast exactly the same rays.
#include <math.h>

#include "engine/core/hd.h"

namespace dismantle::cspace {

// The frustum basis: u = normalize(e × d) for the world axis e least aligned with d (lowest index
// on ties), w = d × u.
DISMANTLE_HD inline void frustumBasis(const double* d, double* u, double* w) {
  int e = 0;
  double best = d[0] < 0 ? -d[0] : d[0];
  for (int c = 1; c < 3; ++c) {
    const double a = d[c] < 0 ? -d[c] : d[c];
    if (a < best) {
      best = a;
      e = c;
    }
  }
  double ex[3] = {0, 0, 0};
  ex[e] = 1;
  double x[3] = {ex[1] * d[2] - ex[2] * d[1], ex[2] * d[0] - ex[0] * d[2], ex[0] * d[1] - ex[1] * d[0]};
  const double len = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  for (int c = 0; c < 3; ++c) u[c] = x[c] / len;
  w[0] = d[1] * u[2] - d[2] * u[1];
  w[1] = d[2] * u[0] - d[0] * u[2];
  w[2] = d[0] * u[1] - d[1] * u[0];
}

// Sample (i, j), bit k = j·res + i: normalize(d + h·((2i+1)/res − 1)·u + h·((2j+1)/res − 1)·w),
// h = tan(α/2) (passed in, computed once by the caller). The centre sample is d itself.
DISMANTLE_HD inline void sampleDirection(const double* d, const double* u, const double* w, double h, int res,
                                         int i, int j, double* out) {
  if (2 * i + 1 == res && 2 * j + 1 == res) {
    for (int c = 0; c < 3; ++c) out[c] = d[c];
    return;
  }
  const double si = h * ((2.0 * i + 1.0) / res - 1.0);
  const double sj = h * ((2.0 * j + 1.0) / res - 1.0);
  double v[3];
  for (int c = 0; c < 3; ++c) v[c] = d[c] + si * u[c] + sj * w[c];
  const double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int c = 0; c < 3; ++c) out[c] = v[c] / len;
}

}  // namespace dismantle::cspace
