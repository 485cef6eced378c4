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

#include "engine/core/error.h"
#include "engine/core/hd.h"
#include "engine/preprocess/cspace/ray_caster.h"

namespace dismantle::cspace {

// The region's grid as plain data (host or device pointers): what mayMeet reads, so the GPU's
// C-space build (gpu/cuda_cspace_build.cu) asks the same question with the same arithmetic.
struct RegionGrid {
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  double inv[3] = {0, 0, 0};  // cells per unit length
  int n[3] = {1, 1, 1};
  const std::uint64_t* bits = nullptr;  // reached cells, x-major
  const std::uint32_t* sum = nullptr;   // (n+1)³ prefix counts of reached cells

  // False only if no query can meet the closed box [blo, bhi].
  DISMANTLE_HD inline bool mayMeet(const double* blo, const double* bhi) const;

  DISMANTLE_HD bool bit(int i, int j, int k) const {
    const std::size_t c = (static_cast<std::size_t>(i) * n[1] + static_cast<std::size_t>(j)) * n[2] +
                          static_cast<std::size_t>(k);
    return (bits[c / 64] >> (c % 64)) & 1;
  }
  DISMANTLE_HD std::uint32_t at(int i, int j, int k) const {
    return sum[(static_cast<std::size_t>(i) * (n[1] + 1) + static_cast<std::size_t>(j)) * (n[2] + 1) +
               static_cast<std::size_t>(k)];
  }
};

class QueryRegion {
 public:
  // The region of a job's queries over the obstacle box [lo, hi] (b − a over both
  // representatives' vertices); `cells` per axis (at most 64). Empty when a region would not prune:
  // no queries at all is a region of nothing, which the caller never builds (no job).
  // hostSums false leaves out the prefix sums, for a caster that computes them itself (the GPU's
  // C-space build): such a region answers no mayMeet on the host.
  static std::optional<QueryRegion> of(const std::vector<AnyHitQuery>& anyHit,
                                       const std::vector<FirstStopQuery>& firstStop, double delta,
                                       const double* lo, const double* hi, int cells, bool hostSums = true);

  // False only if no query can meet the closed box [lo, hi]. The C-space build asks it for every
  // chunk of candidates and every candidate in a reached chunk.
  bool mayMeet(const double* lo, const double* hi) const {
    if (sum_.empty()) throw Error("internal error: a query region without prefix sums asked on the host");
    return grid().mayMeet(lo, hi);
  }
  // The grid over this region's own arrays (valid while it lives and is not moved); the GPU
  // copies the arrays and points a copy of the grid at them.
  RegionGrid grid() const {
    RegionGrid g;
    for (int c = 0; c < 3; ++c) g.lo[c] = lo_[c], g.hi[c] = hi_[c], g.inv[c] = inv_[c], g.n[c] = n_[c];
    g.bits = bits_.data();
    g.sum = sum_.data();
    return g;
  }
  const std::vector<std::uint64_t>& bits() const { return bits_; }
  const std::vector<std::uint32_t>& sums() const { return sum_; }  // empty without hostSums
  std::size_t sumCount() const {  // (n+1)³, with or without the host's copy
    return static_cast<std::size_t>(n_[0] + 1) * static_cast<std::size_t>(n_[1] + 1) * static_cast<std::size_t>(n_[2] + 1);
  }

  // Share of grid cells some query may reach (what is left to build, roughly).
  double reachedFraction() const { return reached_; }
  std::size_t families() const { return families_; }  // distinct ones (duplicates dropped)

 private:
  double lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0};
  double inv_[3] = {0, 0, 0};  // cells per unit length
  int n_[3] = {1, 1, 1};
  std::vector<std::uint64_t> bits_;  // reached cells, x-major
  std::vector<std::uint32_t> sum_;   // (n+1)³ prefix counts of reached cells
  double reached_ = 0;
  std::size_t families_ = 0;
};

DISMANTLE_HD inline bool RegionGrid::mayMeet(const double* blo, const double* bhi) const {
  int b[3], e[3];
  for (int c = 0; c < 3; ++c) {
    if (!(blo[c] >= lo[c] && bhi[c] <= hi[c])) return true;  // outside the grid (or NaN): keep
    // Truncation is floor here (both differences are >= 0), and monotone in the coordinate, so
    // every point of the box lands in a cell of [b, e].
    const int bc = static_cast<int>((blo[c] - lo[c]) * inv[c]), ec = static_cast<int>((bhi[c] - lo[c]) * inv[c]);
    b[c] = bc < n[c] - 1 ? bc : n[c] - 1;  // std::min is host-only
    e[c] = (ec < n[c] - 1 ? ec : n[c] - 1) + 1;
  }
  // A box of a few cells: their bits (one small array, in cache); a larger one: prefix sums.
  if ((e[0] - b[0]) * (e[1] - b[1]) * (e[2] - b[2]) <= 8) {
    for (int i = b[0]; i < e[0]; ++i)
      for (int j = b[1]; j < e[1]; ++j)
        for (int k = b[2]; k < e[2]; ++k)
          if (bit(i, j, k)) return true;
    return false;
  }
  const std::uint32_t reached = at(e[0], e[1], e[2]) - at(b[0], e[1], e[2]) - at(e[0], b[1], e[2]) -
                                at(e[0], e[1], b[2]) + at(b[0], b[1], e[2]) + at(b[0], e[1], b[2]) +
                                at(e[0], b[1], b[2]) - at(b[0], b[1], b[2]);
  return reached != 0;
}

}  // namespace dismantle::cspace
