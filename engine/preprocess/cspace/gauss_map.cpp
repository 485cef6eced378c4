#include "engine/preprocess/cspace/gauss_map.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <tbb/parallel_for.h>

#include "engine/geometry/morton.h"
#include "engine/geometry/predicates_impl.h"

namespace dismantle::cspace {
namespace {

struct CellGeometry {
  std::array<std::array<double, 3>, GaussBuckets::kCells> centre;
  std::array<double, GaussBuckets::kCells> radius;
  std::array<double, GaussBuckets::kCells> cosRadius, sinRadius;  // for capOverlapsCell
  // The largest angle from a cube face's normal to a point of one of its cells (the same for
  // every face): max over cells of (angle to the centre + the cell's radius).
  double faceReach = 0;
};

void facePoint(int f, double u, double w, double* out) {
  const int axis = f / 2;
  const double sign = f % 2 ? -1.0 : 1.0;
  out[axis] = sign;
  out[(axis + 1) % 3] = u;
  out[(axis + 2) % 3] = w;
  const double len = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
  for (int c = 0; c < 3; ++c) out[c] /= len;
}

const CellGeometry& geometry() {
  static const CellGeometry g = [] {
    CellGeometry cg;
    constexpr int G = GaussBuckets::kG;
    for (int f = 0; f < 6; ++f)
      for (int i = 0; i < G; ++i)
        for (int j = 0; j < G; ++j) {
          const int c = (f * G + i) * G + j;
          const double u0 = -1 + 2.0 * i / G, u1 = -1 + 2.0 * (i + 1) / G;
          const double w0 = -1 + 2.0 * j / G, w1 = -1 + 2.0 * (j + 1) / G;
          facePoint(f, 0.5 * (u0 + u1), 0.5 * (w0 + w1), cg.centre[c].data());
          double r = 0, corner[3];
          // the farthest point of a cell from its centre direction is one of its corners
          for (double u : {u0, u1})
            for (double w : {w0, w1}) {
              facePoint(f, u, w, corner);
              r = std::max(r, angleBetween(cg.centre[c].data(), corner));
            }
          cg.radius[c] = r;
          cg.cosRadius[c] = std::cos(r);
          cg.sinRadius[c] = std::sin(r);
          double normal[3] = {0, 0, 0};
          normal[f / 2] = f % 2 ? -1.0 : 1.0;
          cg.faceReach = std::max(cg.faceReach, angleBetween(normal, cg.centre[c].data()) + r);
        }
    return cg;
  }();
  return g;
}

}  // namespace

double angleBetween(const double* a, const double* b) {
  const double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return std::acos(std::max(-1.0, std::min(1.0, d)));
}

bool unitCross(const double* o, const double* p, const double* q, double* out) {
  double u[3], v[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = p[k] - o[k];
    v[k] = q[k] - o[k];
  }
  double n[3];
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    n[k] = u[i] * v[j] - u[j] * v[i];
  }
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  const double uv = std::sqrt((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
  // differences and cross product each off by a few ulps of |u||v|: the angle by that over |n|
  if (!(len > 0) || 16 * pred::kEps * uv > 0.25 * kCapMargin * len) return false;
  for (int k = 0; k < 3; ++k) out[k] = n[k] / len;
  return true;
}

// Bounding cap of unit vectors (axis = normalised sum; whole sphere when that is ill-defined or
// wider than a hemisphere quarter, where caps stop being convex enough to be useful).
Cap boundingCap(const std::vector<const double*>& pts) {
  Cap c;
  double s[3] = {0, 0, 0};
  for (const double* p : pts) {
    if (p[0] == 0 && p[1] == 0 && p[2] == 0) {
      c.radius = kWholeSphere;
      return c;
    }
    for (int k = 0; k < 3; ++k) s[k] += p[k];
  }
  const double len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  if (pts.empty() || len < 1e-6) {
    c.radius = kWholeSphere;
    return c;
  }
  for (int k = 0; k < 3; ++k) c.axis[k] = s[k] / len;
  double r = 0;
  for (const double* p : pts) r = std::max(r, angleBetween(c.axis, p));
  c.radius = r + kCapMargin;
  if (c.radius >= kWholeSphere) c.radius = kWholeSphere;
  return c;
}

CapReach CapReach::of(const Cap& c) {
  CapReach r;
  r.symmetric = c.symmetric;
  if (c.none) {
    r.minDot = 3;  // no direction
    return r;
  }
  if (c.radius >= kWholeSphere) return r;
  for (int k = 0; k < 3; ++k) r.axis[k] = c.axis[k];
  r.cosR = std::cos(c.radius);
  r.sinR = std::sin(c.radius);
  // One more kCapMargin than the cap, and 8 ulps of the dot product of two rounded unit vectors:
  // a direction the cap holds always passes.
  r.minDot = std::cos(c.radius + kCapMargin) - 8 * pred::kEps;
  return r;
}

const double* GaussBuckets::cellCentre(int c) { return geometry().centre[c].data(); }
double GaussBuckets::cellRadius(int c) { return geometry().radius[c]; }

int GaussBuckets::cellOf(const double* v) {
  int axis = 0;
  for (int c = 1; c < 3; ++c)
    if (std::abs(v[c]) > std::abs(v[axis])) axis = c;
  const double m = std::abs(v[axis]);
  const int f = 2 * axis + (v[axis] < 0 ? 1 : 0);
  auto index = [&](double x) { return std::clamp(static_cast<int>(std::floor((x / m + 1) * 0.5 * kG)), 0, kG - 1); };
  const int i = index(v[(axis + 1) % 3]), j = index(v[(axis + 2) % 3]);
  return (f * kG + i) * kG + j;
}

namespace {

// Does the cap reach cell c: angleBetween(axis, centre) <= radius + cell radius + kCapMargin? The
// angle's test is a dot product against cos(radius + kCapMargin + cell radius) from the sum
// formula (cosA, sinA the cap's; both radii below kWholeSphere and 0.2, so the sum stays far below
// π and its sine above 0.08): within 1e-15 of the rounded cosine, so a dot product more than
// 1e-12 from it decides exactly as acos would, and only the rare ones closer take the acos. The
// same cells as the acos of every pair, at a fraction of its cost (the groups' topologies took
// 2CylinderEngine 0.7 CPU-s of acos).
bool capOverlapsCell(const Cap& cap, double cosA, double sinA, const CellGeometry& g, int c) {
  const double* centre = g.centre[c].data();
  const double d = cap.axis[0] * centre[0] + cap.axis[1] * centre[1] + cap.axis[2] * centre[2];
  const double cosT = cosA * g.cosRadius[c] - sinA * g.sinRadius[c];
  if (d > cosT + 1e-12) return true;
  if (d < cosT - 1e-12) return false;
  return angleBetween(cap.axis, centre) <= cap.radius + g.radius[c] + kCapMargin;
}

// box (lo[3], hi[3]) grown to hold other (lo[3], hi[3]).
void grow(double* box, const double* other) {
  for (int c = 0; c < 3; ++c) {
    box[c] = std::min(box[c], other[c]);
    box[3 + c] = std::max(box[3 + c], other[3 + c]);
  }
}

}  // namespace

void GaussBuckets::build(const std::vector<Cap>& caps, const std::vector<bool>& active, const std::vector<double>& boxes) {
  const CellGeometry& g = geometry();
  const std::size_t n = caps.size();
  // Morton codes of the item box centres: every list is in (code, index) order, which one sort
  // of the items gives all lists at once when they are filled in that order.
  double all[6] = {HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL};  // lo[3], hi[3]
  for (std::size_t i = 0; i < n; ++i) grow(all, &boxes[6 * i]);
  const double* lo = all;
  const double* hi = all + 3;
  std::vector<std::uint64_t> code(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    double t[3];
    for (int c = 0; c < 3; ++c) {
      const double span = hi[c] - lo[c];
      t[c] = span > 0 ? (0.5 * (boxes[6 * i + c] + boxes[6 * i + 3 + c]) - lo[c]) / span : 0.0;
    }
    code[i] = mortonCode(t);
  }
  std::vector<std::uint32_t> byCode(n);
  for (std::size_t i = 0; i < n; ++i) byCode[i] = static_cast<std::uint32_t>(i);
  std::sort(byCode.begin(), byCode.end(),
            [&](std::uint32_t x, std::uint32_t y) { return code[x] != code[y] ? code[x] < code[y] : x < y; });

  // Each item's cells as a bit set (items in parallel: the largest group's topology is the
  // blocking stage's serial start), then, in item order, its cells and each cell's count.
  constexpr int kWords = (kCells + 63) / 64;
  std::vector<std::array<std::uint64_t, kWords>> hits(n);
  std::vector<bool> always(n, false);
  for (std::size_t i = 0; i < n; ++i) always[i] = active[i] && !caps[i].none && caps[i].radius >= kWholeSphere;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 512), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      hits[i].fill(0);
      if (!active[i] || caps[i].none || always[i]) continue;
      const auto set = [&](int c) { hits[i][c / 64] |= std::uint64_t{1} << (c % 64); };
      const double reach = caps[i].radius + kCapMargin;
      const double cosA = std::cos(reach), sinA = std::sin(reach);
      // A cube face whose normal is farther from the axis than the cap's reach plus the farthest
      // reach of any of its cells (less rounding) holds no cell of the cap: skipped whole.
      const double faceLimit = reach + g.faceReach + 1e-9;
      const double cosFace = faceLimit < 3.14 ? std::cos(faceLimit) : -2.0;
      for (int f = 0; f < 6; ++f) {
        const double towards = (f % 2 ? -1.0 : 1.0) * caps[i].axis[f / 2];  // axis · face normal
        if (towards < cosFace) continue;
        for (int c = f * kG * kG; c < (f + 1) * kG * kG; ++c)
          if (capOverlapsCell(caps[i], cosA, sinA, g, c)) {
            set(c);
            if (caps[i].symmetric) set(antipode(c));
          }
      }
    }
  });
  std::vector<std::uint32_t> count(kCells, 0);
  cellStart_.assign(n + 1, 0);
  cells_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    cellStart_[i] = static_cast<std::uint32_t>(cells_.size());
    for (int w = 0; w < kWords; ++w)
      for (std::uint64_t bits = hits[i][w]; bits != 0; bits &= bits - 1) {
        const int c = 64 * w + __builtin_ctzll(bits);
        ++count[c];
        cells_.push_back(static_cast<std::uint32_t>(c));
      }
  }
  cellStart_[n] = static_cast<std::uint32_t>(cells_.size());
  start_.assign(kCells + 1, 0);
  for (int c = 0; c < kCells; ++c) start_[c + 1] = start_[c] + count[c];
  items_.assign(start_[kCells], 0);
  always_.clear();
  std::vector<std::uint32_t> cursor(start_.begin(), start_.end() - 1);
  for (const std::uint32_t i : byCode) {
    if (always[i]) always_.push_back(i);
    for (std::uint32_t k = cellStart_[i]; k < cellStart_[i + 1]; ++k) items_[cursor[cells_[k]]++] = i;
  }

  chunkStart_.assign(kCells + 2, 0);
  chunkBox_.clear();
  for (int l = 0; l <= kAlways; ++l) {
    chunkStart_[l] = static_cast<std::uint32_t>(chunkBox_.size() / 6);
    const std::uint32_t* items = listBegin(l);
    const std::size_t len = listSize(l);
    for (std::size_t first = 0; first < len; first += kChunk) {
      double box[6] = {HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
      for (std::size_t k = first; k < std::min(len, first + kChunk); ++k) grow(box, &boxes[6 * items[k]]);
      chunkBox_.insert(chunkBox_.end(), box, box + 6);
    }
  }
  chunkStart_[kCells + 1] = static_cast<std::uint32_t>(chunkBox_.size() / 6);
  groupStart_.assign(kCells + 2, 0);
  groupBox_.clear();
  for (int l = 0; l <= kAlways; ++l) {
    groupStart_[l] = static_cast<std::uint32_t>(groupBox_.size() / 6);
    for (std::uint32_t k = chunkStart_[l]; k < chunkStart_[l + 1]; k += kGroup) {
      double box[6] = {HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
      for (std::uint32_t q = k; q < std::min(chunkStart_[l + 1], k + kGroup); ++q) grow(box, &chunkBox_[6 * q]);
      groupBox_.insert(groupBox_.end(), box, box + 6);
    }
  }
  groupStart_[kCells + 1] = static_cast<std::uint32_t>(groupBox_.size() / 6);
}

}  // namespace dismantle::cspace
