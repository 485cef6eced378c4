#include "ui/plan/explosion_guidelines.h"

#include <algorithm>
#include <cmath>

namespace dismantle::ui {
namespace {

// Light and cool, unlike the warm action arrows and the red required parts: an illustrator's
// construction line that reads on the dark background without competing with the parts.
const Eigen::Vector4f kGuideline{0.78f, 0.84f, 0.92f, 1.0f};

}  // namespace

std::vector<Guideline> explosionGuidelines(PlanSession& session, const ExplosionLayout& layout) {
  std::vector<Guideline> out;
  const PartitionTree& tree = session.planner().tree();
  const double delta = session.info().delta;
  for (const SequenceStep& s : session.plan().sequence) {
    const auto own = layout.partitionOffset.find(s.partition);
    if (own == layout.partitionOffset.end() || own->second.squaredNorm() == 0) continue;
    // Where the parent chain displays this partition's home: the offsets of the moved
    // partitions that hold it.
    Vec3 carried = Vec3::Zero();
    for (int y = tree.node(s.partition).parent; y > PartitionTree::kRoot; y = tree.node(y).parent)
      if (const auto it = layout.partitionOffset.find(y); it != layout.partitionOffset.end()) carried += it->second;
    Aabb home;
    for (int q : tree.node(s.partition).parts) home.extend(session.assembly().partBox(q));
    Guideline g;
    g.partition = s.partition;
    g.points.push_back(home.center() + carried);
    // The layout moves the partition along its path's finite legs, then along the last one as far
    // as it must (explosion.cpp): the line bends where the path does.
    const std::vector<Vec3> path = s.action.path(delta);
    Vec3 at = g.points.front();
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      at += path[k];
      if (path[k].squaredNorm() > 0) g.points.push_back(at);
    }
    const Vec3 end = g.points.front() + own->second;
    if ((end - g.points.back()).squaredNorm() > 0) g.points.push_back(end);
    out.push_back(std::move(g));
  }
  return out;
}

void addExplosionGuidelines(OverlayRenderer& overlay, const std::vector<Guideline>& lines, double diameter) {
  const double L = std::max(diameter, 1e-9);
  const float radius = float(0.0025 * L);
  const double dash = 0.014 * L, gap = 0.009 * L;
  for (const Guideline& g : lines) {
    overlay.addSphere(g.points.front().cast<float>(), radius * 2.4f, kGuideline);
    // Dashes run on across the bends, so the pattern does not restart at each corner.
    bool on = true;
    double left = dash;  // of the current dash or gap
    for (std::size_t k = 0; k + 1 < g.points.size(); ++k) {
      const Vec3 a = g.points[k], b = g.points[k + 1];
      const double length = (b - a).norm();
      const Vec3 u = length > 0 ? Vec3((b - a) / length) : Vec3::Zero();
      for (double t = 0; t < length;) {
        const double step = std::min(left, length - t);
        if (on) overlay.addTube((a + u * t).cast<float>(), (a + u * (t + step)).cast<float>(), radius, kGuideline);
        t += step;
        left -= step;
        if (left <= 0) on = !on, left = on ? dash : gap;
      }
    }
  }
}

}  // namespace dismantle::ui
