#include "engine/plan/explosion_travel.h"

#include <algorithm>
#include <limits>

namespace dismantle {

TravelInterval overlapInterval(const Aabb& box, const Vec3& u, const Aabb& o) {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double l = o.lo[a] - box.hi[a], h = o.hi[a] - box.lo[a];  // need l < t·u < h
    if (u[a] == 0) {
      if (!(l < 0 && 0 < h)) return {0, 0};
      continue;
    }
    double t0 = l / u[a], t1 = h / u[a];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  return {lo, hi};
}

double firstFreeTravel(std::vector<TravelInterval>& blocked) {
  std::sort(blocked.begin(), blocked.end());
  double t = 0;
  for (auto [lo, hi] : blocked) {
    if (!(lo < hi) || hi <= 0) continue;  // never overlaps, or only behind the start
    if (lo >= t) break;                   // open intervals: t = lo is touching, clear
    t = std::max(t, hi);
  }
  return t;
}

double firstClearTravel(const Aabb& box, const Vec3& u, const std::vector<Aabb>& obstacles) {
  std::vector<TravelInterval> blocked;
  blocked.reserve(obstacles.size());
  for (const Aabb& o : obstacles) blocked.push_back(overlapInterval(box, u, o));
  return firstFreeTravel(blocked);
}

}  // namespace dismantle
