#pragma once
// Gauss-map buckets that make Li & McMains culling output-sensitive (§4.1.5.1). A convex vertex
// can only pass rule 1 against faces whose (negated) normal lies in its normal cone, and a convex
// edge pair can only pass rule 2 if their normal arcs meet (Li & McMains derive the rules from the
// Gauss map). Cones and arcs are enclosed in spherical caps, caps are bucketed on a cube map, and
// only candidates whose caps can meet are handed to the exact rule. The buckets are a
// conservative prefilter: every decision is still the exact rule, with margins on the caps.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/core/hd.h"

namespace dismantle::cspace {

struct Cap {
  double axis[3] = {0, 0, 1};
  double radius = 0;  // radians; >= kWholeSphere means "anywhere"
  // The set is the cap and its antipode. A flat edge or flat vertex (all its faces coplanar with
  // normal n) passes its rule for c = ±n alike, because zeros satisfy both sign cases.
  bool symmetric = false;
  // No direction at all: the rule can never pass (a vertex whose rule-1 cone is {0},
  // surface_gauss.cpp's dualCone). Such items are in no list.
  bool none = false;
};
inline constexpr double kWholeSphere = 1.5;  // caps this wide are not bucketed (kept always)

class GaussBuckets {
 public:
  static constexpr int kG = 8;
  static constexpr int kCells = 6 * kG * kG;

  static constexpr int kChunk = 16;       // items per chunk of a list (query_region.h prunes chunks)
  static constexpr int kGroup = 16;       // chunks per group: a second level of boxes
  static constexpr int kAlways = kCells;  // forChunks: the list of items too wide to bucket

  // items[i] with caps[i]; items with active[i] == false are not added at all. boxes holds each
  // item's box in space (lo[3], hi[3]): every list is ordered along a Morton curve of the box
  // centres, so consecutive items lie close together and chunk and group boxes are small.
  void build(const std::vector<Cap>& caps, const std::vector<bool>& active, const std::vector<double>& boxes);

  // Visits list l: a cell's list holds the items whose cap overlaps cell l (each once), kAlways's
  // the active items too wide to bucket (candidates for every query). A group of kGroup chunks,
  // then a chunk of kChunk items, whose box (lo[3], hi[3]) reached(box) rejects is skipped whole:
  // f(begin, end, kept) sees every item once, in chunks (kept) or skipped ranges (!kept).
  template <class R, class F>
  void forChunks(int l, R&& reached, F&& f) const {
    const std::uint32_t* items = listBegin(l);
    const std::size_t n = listSize(l);
    const double* chunkBox = chunkBox_.data() + 6 * static_cast<std::size_t>(chunkStart_[l]);
    const double* groupBox = groupBox_.data() + 6 * static_cast<std::size_t>(groupStart_[l]);
    constexpr std::size_t kGroupItems = std::size_t{kChunk} * kGroup;
    for (std::size_t g = 0; g < n; g += kGroupItems, groupBox += 6) {
      const std::size_t ge = std::min(n, g + kGroupItems);
      if (ge - g > kChunk && !reached(groupBox)) {
        f(items + g, items + ge, false);
        continue;
      }
      for (std::size_t i = g; i < ge; i += kChunk) {
        const std::size_t e = std::min(ge, i + kChunk);
        f(items + i, items + e, reached(chunkBox + 6 * (i / kChunk)));
      }
    }
  }

  // Cells overlapped by item i's cap (empty for "always" items).
  const std::uint32_t* cellsOfBegin(std::uint32_t i) const { return cells_.data() + cellStart_[i]; }
  const std::uint32_t* cellsOfEnd(std::uint32_t i) const { return cells_.data() + cellStart_[i + 1]; }

  static int cellOf(const double* dir);  // dir need not be unit; must be non-zero
  // Cell c's centre direction (unit) and angular radius: a cap is in c's list when
  // angleBetween(axis, centre) <= cap radius + cell radius + kCapMargin (or, symmetric, in the
  // antipode's).
  static const double* cellCentre(int c);
  static double cellRadius(int c);
  // The point-reflected cell.
  DISMANTLE_HD static int antipode(int c) {
    const int f = c / (kG * kG), i = (c / kG) % kG, j = c % kG;
    return ((f ^ 1) * kG + (kG - 1 - i)) * kG + (kG - 1 - j);
  }

  // The lists as flat arrays (the GPU's C-space build copies them): a cell l's items are
  // listItems()[listStart()[l], listStart()[l + 1]), kAlways's alwaysItems(); item i's cells are
  // itemCells()[itemCellStart()[i], itemCellStart()[i + 1]), ascending.
  const std::vector<std::uint32_t>& listStart() const { return start_; }
  const std::vector<std::uint32_t>& listItems() const { return items_; }
  const std::vector<std::uint32_t>& alwaysItems() const { return always_; }
  const std::vector<std::uint32_t>& itemCellStart() const { return cellStart_; }
  const std::vector<std::uint32_t>& itemCells() const { return cells_; }

 private:
  std::vector<std::uint32_t> start_, items_;
  std::vector<std::uint32_t> cellStart_, cells_;
  std::vector<std::uint32_t> always_;
  const std::uint32_t* listBegin(int l) const { return l == kAlways ? always_.data() : items_.data() + start_[l]; }
  std::size_t listSize(int l) const { return l == kAlways ? always_.size() : start_[l + 1] - start_[l]; }
  std::vector<std::uint32_t> chunkStart_;  // per list (cells, then always): its first chunk
  std::vector<double> chunkBox_;           // 6 per chunk
  std::vector<std::uint32_t> groupStart_;  // per list: its first group
  std::vector<double> groupBox_;           // 6 per group of kGroup chunks
};

// Angle between unit vectors (clamped acos).
double angleBetween(const double* a, const double* b);
inline constexpr double kCapMargin = 1e-7;  // radians: covers every rounding of caps and normals

// A cap as one dot product: the exact rule a bucket hands a candidate to can only pass where the
// candidate's direction lies in the cap (that is what makes the buckets sound), so a direction
// clearly outside it is rejected without the rule. The buckets' cells are about 11° wide; caps of
// CAD vertices (flat ones: a point; cylinder rims: a few degrees) are far narrower, and most
// candidates a cell hands over fail here at a fraction of the rule's cost (issue 11).
struct CapReach {
  double axis[3] = {0, 0, 1};
  double minDot = -2;  // cos(radius + kCapMargin) less rounding; -2: anywhere, 3: nowhere
  double cosR = -1, sinR = 0;  // of the radius (edge pairs: capsApart)
  bool symmetric = false;
  static CapReach of(const Cap& c);
  DISMANTLE_HD bool anywhere() const { return minDot < -1; }
  // dir unit (rounded): may dir (or, for a symmetric cap, −dir) lie in the cap?
  DISMANTLE_HD bool mayHold(const double* dir) const {
    const double d = axis[0] * dir[0] + axis[1] * dir[1] + axis[2] * dir[2];
    return d >= minDot || (symmetric && -d >= minDot);
  }
};

// Are −a's cap and b's apart by more than their radii and kCapMargin (either symmetric: both
// ways)? cos(ra + rb) = cos ra cos rb − sin ra sin rb, and cos(x + m) >= cos x − m, so a dot
// product below cos(ra + rb) − kCapMargin (less rounding) is an angle beyond the reach: no acos.
DISMANTLE_HD inline bool capsApart(const CapReach& a, const CapReach& b) {
  if (a.anywhere() || b.anywhere()) return false;  // radii below kWholeSphere: ra + rb < π
  const double limit = a.cosR * b.cosR - a.sinR * b.sinR - kCapMargin - 1e-14;
  const double d = -(a.axis[0] * b.axis[0] + a.axis[1] * b.axis[1] + a.axis[2] * b.axis[2]);  // (−a)·b
  return d < limit && (!(a.symmetric || b.symmetric) || -d < limit);
}

// Bounding cap of unit vectors (axis = normalised sum, radius + kCapMargin); the whole sphere
// when a vector is zero (no normal), the sum is ill-defined or the cap is wider than kWholeSphere.
Cap boundingCap(const std::vector<const double*>& pts);

// Unit vector of (p − o) × (q − o) into out; false when rounding could turn it by more than a
// quarter of kCapMargin (slivers, zero area): the differences and the cross product are each off
// by a few ulps of |p − o||q − o|, which turns the normal by that over its length. Sets built from
// such a normal are not bucketed.
bool unitCross(const double* o, const double* p, const double* q, double* out);

}  // namespace dismantle::cspace
