#include "engine/animation/animation_path.h"

#include <algorithm>

#include "engine/plan/explosion.h"

namespace dismantle {
namespace {

// Smoothstep: zero velocity at both ends of a segment, so consecutive segments join without a jump
// in position and the rest at a stop reads as one.
double ease(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

}  // namespace

AnimationPath::AnimationPath(const std::vector<Vec3>& translations, const PathTiming& timing) {
  Vec3 at = Vec3::Zero();
  double t = 0;
  for (const Vec3& leg : translations) {
    const double length = leg.norm();
    if (!(length > 0)) continue;
    if (!segments_.empty() && timing.dwell > 0) {  // rest at the stop before turning (§4.2.5.2)
      segments_.push_back({at, at, t, timing.dwell});
      t += timing.dwell;
    }
    const double duration = std::max(timing.minSegment, length / std::max(timing.speed, 1e-12));
    segments_.push_back({at, at + leg, t, duration});
    at += leg;
    t += duration;
  }
}

Vec3 AnimationPath::at(double t) const {
  if (segments_.empty()) return Vec3::Zero();
  if (t <= 0) return segments_.front().from;
  for (const PathSegment& s : segments_)
    if (t < s.start + s.duration) {
      const double u = s.duration > 0 ? (t - s.start) / s.duration : 1.0;
      return s.from + ease(u) * (s.to - s.from);
    }
  return segments_.back().to;
}

std::vector<Vec3> AnimationPath::corners() const {
  std::vector<Vec3> out{Vec3::Zero()};
  for (const PathSegment& s : segments_)
    if (s.to != s.from) out.push_back(s.to);
  return out;
}

std::vector<Vec3> finiteRemovalPath(const ChosenAction& action, double delta, const Aabb& box, const Aabb& clearOf,
                                    double minLast) {
  std::vector<Vec3> legs = action.path(delta);
  if (legs.empty()) return legs;
  Vec3 before = Vec3::Zero();
  for (std::size_t k = 0; k + 1 < legs.size(); ++k) before += legs[k];
  const Vec3 u = legs.back().normalized();
  const double travel = clearOf.empty() ? 0.0 : firstClearTravel(box.translated(before), u, {clearOf});
  legs.back() = std::max(travel, minLast) * u;
  return legs;
}

}  // namespace dismantle
