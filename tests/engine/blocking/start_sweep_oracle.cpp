#include "start_sweep_oracle.h"

#include <algorithm>
#include <cmath>

#include "engine/geometry/point_in_solid.h"
#include "engine/geometry/tri_tri_intersect.h"

namespace dismantle::test {
namespace {

TriangleVerts corners(const Mesh& m, const Tri& t, const Vec3& shift) {
  return {m.vertices[t[0]] + shift, m.vertices[t[1]] + shift, m.vertices[t[2]] + shift};
}

Aabb boxOf(const TriangleVerts& v) {
  Aabb b;
  for (const Vec3& p : v) b.extend(p);
  return b;
}

// B's triangles binned by box into a uniform grid; a triangle over too many cells goes to a
// list every query visits.
class TriangleGrid {
 public:
  explicit TriangleGrid(const Mesh& m) : box_(m.bbox()) {
    const int n = static_cast<int>(m.triangles.size());
    dim_ = std::clamp(static_cast<int>(std::cbrt(static_cast<double>(n))) + 1, 1, 64);
    cells_.resize(static_cast<std::size_t>(dim_) * dim_ * dim_);
    for (int t = 0; t < n; ++t) {
      const Aabb b = boxOf(corners(m, m.triangles[t], Vec3::Zero()));
      boxes_.push_back(b);
      int lo[3], hi[3];
      range(b, lo, hi);
      const long span = long(hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
      if (span > 64) {
        big_.push_back(t);
        continue;
      }
      for (int x = lo[0]; x <= hi[0]; ++x)
        for (int y = lo[1]; y <= hi[1]; ++y)
          for (int z = lo[2]; z <= hi[2]; ++z) cells_[index(x, y, z)].push_back(t);
    }
    seen_.assign(boxes_.size(), 0);
  }

  // Calls f(t) once for each triangle whose box overlaps q; stops when f returns true.
  template <class F>
  bool any(const Aabb& q, F&& f) {
    if (!q.overlaps(box_)) return false;
    ++stamp_;
    auto visit = [&](int t) {
      if (seen_[t] == stamp_) return false;
      seen_[t] = stamp_;
      return boxes_[t].overlaps(q) && f(t);
    };
    for (int t : big_)
      if (visit(t)) return true;
    int lo[3], hi[3];
    range(q, lo, hi);
    for (int x = lo[0]; x <= hi[0]; ++x)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int z = lo[2]; z <= hi[2]; ++z)
          for (int t : cells_[index(x, y, z)])
            if (visit(t)) return true;
    return false;
  }

 private:
  int cell(double v, int axis) const {
    const double w = box_.hi[axis] - box_.lo[axis];
    if (!(w > 0)) return 0;
    return std::clamp(static_cast<int>((v - box_.lo[axis]) / w * dim_), 0, dim_ - 1);
  }
  void range(const Aabb& b, int* lo, int* hi) const {
    for (int k = 0; k < 3; ++k) lo[k] = cell(b.lo[k], k), hi[k] = cell(b.hi[k], k);
  }
  std::size_t index(int x, int y, int z) const { return (static_cast<std::size_t>(x) * dim_ + y) * dim_ + z; }

  Aabb box_;
  int dim_ = 1;
  std::vector<std::vector<int>> cells_;
  std::vector<int> big_;
  std::vector<Aabb> boxes_;
  std::vector<unsigned> seen_;
  unsigned stamp_ = 0;
};

}  // namespace

PlacedShape placeShape(const Mesh& groupShape, const Vec3& offset, bool solid) {
  return {groupShape.translated(offset), solid};
}

bool overlapsBruteForce(const PlacedShape& a, const Vec3& shift, const PlacedShape& b) {
  if (a.mesh.vertices.empty() || b.mesh.vertices.empty()) return false;
  if (!a.mesh.bbox().translated(shift).overlaps(b.mesh.bbox())) return false;
  TriangleGrid grid(b.mesh);
  for (const Tri& ta : a.mesh.triangles) {
    const TriangleVerts va = corners(a.mesh, ta, shift);
    if (grid.any(boxOf(va),
                 [&](int t) { return trianglesIntersect(va, corners(b.mesh, b.mesh.triangles[t], Vec3::Zero())); }))
      return true;
  }
  if (!a.solid || !b.solid) return false;
  // The surfaces are apart: one contains the other iff one vertex of it lies inside.
  return std::abs(windingNumber(b.mesh, a.mesh.vertices.front() + shift)) > 0.5 ||
         std::abs(windingNumber(a.mesh, b.mesh.vertices.front() - shift)) > 0.5;
}

bool motionHits(const PlacedShape& a, const Vec3& start, const PlacedShape& b, const Vec3& w, SweepExtent extent,
                double eta) {
  const double len = w.norm();
  const Vec3 unit = w / len;
  const Vec3 from = start + eta * unit;
  if (overlapsBruteForce(a, from, b)) return true;
  const Vec3 rest = extent == SweepExtent::Segment ? w * std::max(0.0, 1.0 - eta / len) : w;
  if (extent == SweepExtent::Segment && !(rest.norm() > 0)) return false;
  return sweepHits(SweepShape(a.mesh, from), SweepShape(b.mesh, Vec3::Zero()), rest, extent);
}

}  // namespace dismantle::test
