#pragma once
// Animation paths (thesis §4.2.5.2): a removal action as a sequence of timed translations from
// the partition's initial place. A singular action is one segment; a dual action has one
// intermediate stop (a short rest after the primary motion), an extended motion one per bend.
// The action's last translation goes to infinity (SPEC §2): it is cut where the partition's box
// clears what it is removed from, so a loop shows the whole removal and then starts over.
#include <vector>

#include "engine/geometry/types.h"
#include "engine/plan/plan_types.h"

namespace dismantle {

// How fast paths play: constant speed per segment, eased at both ends, so a dual action visibly
// comes to rest at its stop before it turns.
struct PathTiming {
  double speed = 0;         // world units per second; 0: buildPhases takes L / 4 (must be > 0 here)
  double minSegment = 0.6;  // seconds: a short leg still reads as a motion
  double dwell = 0.3;       // seconds of rest at each intermediate stop
};

struct PathSegment {
  Vec3 from = Vec3::Zero(), to = Vec3::Zero();  // offsets from the initial place
  double start = 0, duration = 0;               // seconds; from == to is a rest at a stop
};

class AnimationPath {
 public:
  AnimationPath() = default;
  // `translations`: finite legs in order (see finiteRemovalPath); zero legs are dropped.
  AnimationPath(const std::vector<Vec3>& translations, const PathTiming& timing);

  // The offset at time t (seconds), clamped to [0, duration()]; continuous in t.
  Vec3 at(double t) const;
  double duration() const { return segments_.empty() ? 0 : segments_.back().start + segments_.back().duration; }
  Vec3 end() const { return segments_.empty() ? Vec3::Zero() : segments_.back().to; }
  // The polyline: zero, each stop, the end (what the camera frames and guidelines follow).
  std::vector<Vec3> corners() const;
  const std::vector<PathSegment>& segments() const { return segments_; }

 private:
  std::vector<PathSegment> segments_;
};

// The action's translations (ChosenAction::path) with the last one, which goes to infinity, cut
// where `box` moved along the path is clear of `clearOf` (touching counts as clear), and at
// least `minLast` long so a partition already outside still visibly leaves.
std::vector<Vec3> finiteRemovalPath(const ChosenAction& action, double delta, const Aabb& box, const Aabb& clearOf,
                                    double minLast);

}  // namespace dismantle
