// Exact orientation signs: the filtered + expansion predicates agree with 128-bit integer
// arithmetic on inputs that are exactly representable, including exactly degenerate ones and
// ones whose magnitudes differ by 2^40 (where the double filter cannot decide).
#include <doctest/doctest.h>

#include <random>

#include "engine/geometry/predicates_impl.h"

using namespace dismantle;

namespace {

__extension__ typedef __int128 I128;  // exact reference arithmetic (g++ extension)

int int128Sign(I128 v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

I128 det3i(const long long* u, const long long* v, const long long* w) {
  const I128 m0 = static_cast<I128>(v[1]) * w[2] - static_cast<I128>(v[2]) * w[1];
  const I128 m1 = static_cast<I128>(v[2]) * w[0] - static_cast<I128>(v[0]) * w[2];
  const I128 m2 = static_cast<I128>(v[0]) * w[1] - static_cast<I128>(v[1]) * w[0];
  return u[0] * m0 + u[1] * m1 + u[2] * m2;
}

}  // namespace

TEST_CASE("diffDet3Sign equals integer arithmetic, degenerate and mixed-magnitude inputs included") {
  std::mt19937_64 rng(7);
  int zeros = 0, filterMisses = 0;
  for (int it = 0; it < 200000; ++it) {
    // integer points with coordinates up to 2^40 (exact in double; differences stay below 2^41)
    const int mode = it % 4;
    auto coord = [&](void) -> long long {
      const long long big = static_cast<long long>(rng() % (1ull << 40)) - (1ll << 39);
      const long long small = static_cast<long long>(rng() % 17) - 8;
      return mode == 0 ? small : (mode == 1 ? big : (rng() % 2 ? big : small));
    };
    long long P[6][3];
    for (auto& p : P)
      for (long long& c : p) c = coord();
    if (mode == 3) {
      // force exact degeneracy: c1 − c0 = α(a1 − a0) + β(b1 − b0) with small integers
      const long long al = static_cast<long long>(rng() % 5) - 2, be = static_cast<long long>(rng() % 5) - 2;
      for (int c = 0; c < 3; ++c) {
        P[0][c] = static_cast<long long>(rng() % 1000);
        P[2][c] = static_cast<long long>(rng() % 1000);
        P[4][c] = static_cast<long long>(rng() % 1000);
        P[5][c] = P[4][c] + al * (P[1][c] - P[0][c]) + be * (P[3][c] - P[2][c]);
      }
      if (rng() % 2) P[5][rng() % 3] += 1;  // or one unit off
    }
    long long u[3], v[3], w[3];
    double D[6][3];
    for (int c = 0; c < 3; ++c) {
      u[c] = P[1][c] - P[0][c];
      v[c] = P[3][c] - P[2][c];
      w[c] = P[5][c] - P[4][c];
      for (int k = 0; k < 6; ++k) D[k][c] = static_cast<double>(P[k][c]);
    }
    const int expected = int128Sign(det3i(u, v, w));
    const int got = pred::diffDet3Sign(D[0], D[1], D[2], D[3], D[4], D[5]);
    zeros += expected == 0;
    if (got != expected) {
      ++filterMisses;
      if (filterMisses < 5) MESSAGE("mismatch at " << it);
    }
  }
  CHECK(zeros > 10000);
  CHECK(filterMisses == 0);
}

TEST_CASE("expansions: sums and products are exact") {
  using namespace pred;
  // (2^60 + 1) * (2^60 - 1) - 2^120 = -1 exactly
  const double a = 1152921504606846976.0;  // 2^60
  const auto x = add(single(a), single(1.0));
  const auto y = add(single(a), single(-1.0));
  const auto p = mul(x, y);
  CHECK(add(p, single(-a * a)).sign() == -1);
  CHECK(add(add(p, single(-a * a)), single(1.0)).sign() == 0);
  CHECK(sub(single(1e300), single(1e300)).sign() == 0);
  CHECK(add(single(1e-300), single(1e300)).sign() == 1);
}
