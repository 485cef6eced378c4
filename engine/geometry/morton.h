#pragma once
// Morton (Z-order) codes: points sorted by them lie close together along the curve, which is
// what the C-space BVH and the Gauss buckets' chunks rely on (any order gives the same answers).
#include <algorithm>
#include <cstdint>

#include "engine/core/hd.h"

namespace dismantle {

// Spreads the low 21 bits of x to every third bit (one axis of a 63-bit code).
DISMANTLE_HD inline std::uint64_t mortonSpread(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

// The 63-bit code of a point given by its position t[c] in [0, 1] along each axis of a box
// (clamped; NaN counts as 0). DISMANTLE_HD: the GPU's C-space build orders primitives the same way.
DISMANTLE_HD inline std::uint64_t mortonCode(const double* t) {
  std::uint64_t code = 0;
  for (int c = 0; c < 3; ++c) {
    const double u = t[c] > 0 ? (t[c] < 1.0 ? t[c] : 1.0) : 0.0;  // std::min is host-only
    code |= mortonSpread(static_cast<std::uint64_t>(u * 2097151.0)) << c;
  }
  return code;
}

}  // namespace dismantle
