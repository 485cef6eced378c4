#include "engine/plan/extended_motion.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>

namespace dismantle {

PartShapes::PartShapes(const Assembly& as, const StaticInfo& info) {
  shapes_.reserve(as.parts.size());
  const bool shrunk = info.shrunkShapes.size() == as.groups.size();
  for (const Part& p : as.parts)
    shapes_.emplace_back(shrunk ? info.shrunkShapes[p.group] : as.groups[p.group].shape, p.offset);
}

bool pathBoxMeets(const Aabb& box, const std::vector<Vec3>& legs, const Aabb& other) {
  Aabb at = box;
  const double margin = 1e-9 * (1.0 + box.diagonal() + other.diagonal() + other.hi.cwiseAbs().maxCoeff());
  for (std::size_t k = 0; k < legs.size(); ++k) {
    const bool last = k + 1 == legs.size();
    const Vec3& w = legs[k];
    double lo = 0, hi = last ? std::numeric_limits<double>::infinity() : 1.0;
    bool empty = false;
    for (int a = 0; a < 3 && !empty; ++a) {
      const double l = other.lo[a] - at.hi[a] - margin, h = other.hi[a] - at.lo[a] + margin;
      if (w[a] == 0) {
        empty = l > 0 || h < 0;
        continue;
      }
      double t0 = l / w[a], t1 = h / w[a];
      if (t0 > t1) std::swap(t0, t1);
      lo = std::max(lo, t0);
      hi = std::min(hi, t1);
      empty = lo > hi;
    }
    if (!empty) return true;
    if (!last) at = at.translated(w);
  }
  return false;
}

std::vector<int> extendedBlockers(const PartShapes& shapes, const std::vector<int>& moving,
                                  const std::vector<Vec3>& legs) {
  if (legs.empty()) return {};
  Aabb box;
  for (int m : moving) box.extend(shapes.shape(m).box());
  std::vector<char> isMoving(shapes.size(), 0);
  for (int m : moving) isMoving[m] = 1;
  std::vector<int> candidates;
  for (int q = 0; q < shapes.size(); ++q)
    if (!isMoving[q] && pathBoxMeets(box, legs, shapes.shape(q).box())) candidates.push_back(q);
  std::vector<char> hit(candidates.size(), 0);
  tbb::parallel_for(std::size_t{0}, candidates.size(), [&](std::size_t k) {
    const SweepShape& still = shapes.shape(candidates[k]);
    for (int m : moving)
      if (pathBoxMeets(shapes.shape(m).box(), legs, still.box()) && pathHits(shapes.shape(m), still, legs)) {
        hit[k] = 1;
        return;
      }
  });
  std::vector<int> out;
  for (std::size_t k = 0; k < candidates.size(); ++k)
    if (hit[k]) out.push_back(candidates[k]);
  return out;
}

}  // namespace dismantle
