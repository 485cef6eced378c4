#pragma once
// What the queries of one group pair can reach (issue 11: "evaluate only what rays can reach
// instead of building every primitive of B ⊕ (−A)"). Every answer of a C-space obstacle is a
// test of its primitives against the rays and segments of CastJob's queries (ray_caster.h), so a
// primitive that no query can touch changes no answer: CSpaceObject::build may leave it out. The
// relations are then exactly those of the whole obstacle, on every backend.
//
// The queries of a pair are few families — a singular action's res² rays from one origin (a thin
// cone of full angle α), a dual's secondary rays from the stops of its primary (a strip of one
// plane), a primary's segment — each covered by a convex set of a few slabs {lo <= n·x <= hi}.
// Those are rasterised conservatively onto a grid of at most 64³ cells over the obstacle's box,
// with 3D prefix sums, so "may a primitive with this box be reached?" is 8 lookups however many
// queries the pair has. Every test is padded to cover rounding; "maybe" keeps the primitive.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/preprocess/cspace/ray_caster.h"

namespace dismantle::cspace {

class QueryRegion {
 public:
  // The region of a job's queries over the obstacle box [lo, hi] (b − a over both
  // representatives' vertices); `cells` per axis (at most 64). Empty when a region would not prune:
  // no queries at all is a region of nothing, which the caller never builds (no job).
  static std::optional<QueryRegion> of(const std::vector<AnyHitQuery>& anyHit,
                                       const std::vector<FirstStopQuery>& firstStop, double delta,
                                       const double* lo, const double* hi, int cells);

  // False only if no query can meet the closed box [lo, hi]. Inline: the C-space build asks it
  // for every chunk of candidates and every candidate in a reached chunk.
  inline bool mayMeet(const double* lo, const double* hi) const;

  // Share of grid cells some query may reach (what is left to build, roughly).
  double reachedFraction() const { return reached_; }
  std::size_t families() const { return families_; }

 private:
  double lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0};
  double inv_[3] = {0, 0, 0};  // cells per unit length
  int n_[3] = {1, 1, 1};
  std::vector<std::uint64_t> bits_;  // reached cells, x-major
  std::vector<std::uint32_t> sum_;   // (n+1)³ prefix counts of reached cells
  double reached_ = 0;
  std::size_t families_ = 0;

  bool bit(int i, int j, int k) const {
    const std::size_t c = (static_cast<std::size_t>(i) * n_[1] + static_cast<std::size_t>(j)) * n_[2] +
                          static_cast<std::size_t>(k);
    return (bits_[c / 64] >> (c % 64)) & 1;
  }
  std::uint32_t at(int i, int j, int k) const {
    return sum_[(static_cast<std::size_t>(i) * (n_[1] + 1) + static_cast<std::size_t>(j)) * (n_[2] + 1) +
                static_cast<std::size_t>(k)];
  }
};

inline bool QueryRegion::mayMeet(const double* lo, const double* hi) const {
  int b[3], e[3];
  for (int c = 0; c < 3; ++c) {
    if (!(lo[c] >= lo_[c] && hi[c] <= hi_[c])) return true;  // outside the grid (or NaN): keep
    // Truncation is floor here (both differences are >= 0), and monotone in the coordinate, so
    // every point of the box lands in a cell of [b, e].
    b[c] = std::min(static_cast<int>((lo[c] - lo_[c]) * inv_[c]), n_[c] - 1);
    e[c] = std::min(static_cast<int>((hi[c] - lo_[c]) * inv_[c]), n_[c] - 1) + 1;
  }
  // A box of a few cells: their bits (one small array, in cache); a larger one: prefix sums.
  if ((e[0] - b[0]) * (e[1] - b[1]) * (e[2] - b[2]) <= 8) {
    for (int i = b[0]; i < e[0]; ++i)
      for (int j = b[1]; j < e[1]; ++j)
        for (int k = b[2]; k < e[2]; ++k)
          if (bit(i, j, k)) return true;
    return false;
  }
  const std::uint32_t n = at(e[0], e[1], e[2]) - at(b[0], e[1], e[2]) - at(e[0], b[1], e[2]) - at(e[0], e[1], b[2]) +
                          at(b[0], b[1], e[2]) + at(b[0], e[1], b[2]) + at(e[0], b[1], b[2]) - at(b[0], b[1], b[2]);
  return n != 0;
}

}  // namespace dismantle::cspace
