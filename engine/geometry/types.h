#pragma once
// Basic geometric vocabulary. Everything geometric is double precision: blocking relations must
// be exact enough that CPU and CUDA agree bit for bit, and that a "free" part really is free.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>

namespace dismantle {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Tri = std::array<std::uint32_t, 3>;

struct Aabb {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());

  bool empty() const { return !(lo.x() <= hi.x() && lo.y() <= hi.y() && lo.z() <= hi.z()); }
  void extend(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Aabb& b) {
    if (b.empty()) return;
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  Aabb translated(const Vec3& t) const { return empty() ? *this : Aabb{lo + t, hi + t}; }
  Vec3 center() const { return 0.5 * (lo + hi); }
  // Length of the diagonal (the assembly diameter L when this is BB0).
  double diagonal() const { return empty() ? 0.0 : (hi - lo).norm(); }
  bool overlaps(const Aabb& b) const {
    return !empty() && !b.empty() && (lo.array() <= b.hi.array()).all() &&
           (b.lo.array() <= hi.array()).all();
  }
};

}  // namespace dismantle
