#include "engine/plan/interference.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "engine/geometry/crack_repair.h"
#include "engine/plan/extended_motion.h"

namespace dismantle {

InterferenceMeter::InterferenceMeter(const Assembly& as, const StaticInfo& info, double tolerance)
    : as_(as), delta_(info.delta) {
  tolerance_ = tolerance >= 0 ? tolerance : info.params.toleranceFor(as.diameter);
  const double scale = std::isfinite(tolerance_) && tolerance_ > 0 ? tolerance_ : 8e-3 * as.diameter;
  precision_ = scale / 8;  // walk step precision/2 + edge spacing precision, halved
  solids_.reserve(as.groups.size());
  std::vector<Mesh> originals;
  for (const PartGroup& g : as.groups) {
    // The same cracks closed as before shrinking (shrink.cpp), so "closed" means the same here.
    Mesh m = closeCracks(g.shape, info.params.crackTolerance * g.shape.bbox().diagonal());
    originals.push_back(m);
    solids_.push_back(std::make_unique<DepthSolid>(std::move(m), precision_));
  }
  for (const Part& p : as.parts) sweeps_.emplace_back(originals[p.group], p.offset);
}

InterferenceMeter::~InterferenceMeter() = default;

namespace {

// Exact sweep of the originals along a finite polyline (every leg a segment).
bool finitePathHits(const SweepShape& moving, const SweepShape& still, const std::vector<Vec3>& legs) {
  SweepShape at = moving;
  for (const Vec3& w : legs) {
    if (w.squaredNorm() > 0 && sweepHits(at, still, w, SweepExtent::Segment)) return true;
    at = at.translated(w);
  }
  return false;
}

}  // namespace

double InterferenceMeter::pairDepth(int moving, int still, const std::vector<Vec3>& legs, bool toInfinity,
                                    double stopAbove) const {
  // A pair's depth depends only on the groups' shapes, their relative placement and the motion,
  // so repeated parts (a nut on each of two columns) share one measurement.
  const Vec3 relative = as_.parts[still].offset - as_.parts[moving].offset;
  std::vector<double> key{relative.x(), relative.y(), relative.z()};
  for (const Vec3& w : legs) key.insert(key.end(), {w.x(), w.y(), w.z()});
  const auto memoKey = std::make_tuple(as_.parts[moving].group, as_.parts[still].group, toInfinity, std::move(key));
  {
    std::lock_guard lock(mutex_);
    // An early stop answers every later question it can: "above x" for any x below its depth.
    if (auto it = memo_.find(memoKey); it != memo_.end() && (it->second.exact || it->second.depth > stopAbove))
      return it->second.depth;
  }
  double depth = 0;
  const bool hits = toInfinity ? pathBoxMeets(sweeps_[moving].box(), legs, sweeps_[still].box()) &&
                                      pathHits(sweeps_[moving], sweeps_[still], legs)
                                : finitePathHits(sweeps_[moving], sweeps_[still], legs);
  if (hits) {
    PenetrationQuery q;
    q.moving = solids_[as_.parts[moving].group].get();
    q.movingOffset = as_.parts[moving].offset;
    q.still = solids_[as_.parts[still].group].get();
    q.stillOffset = as_.parts[still].offset;
    q.legs = legs;
    q.toInfinity = toInfinity;
    q.step = precision_ / 2;
    q.stopAbove = stopAbove;
    depth = maxPenetration(q);
  }
  std::lock_guard lock(mutex_);
  memo_[memoKey] = Memo{depth, !(depth > stopAbove)};
  return depth;
}

StepInterference InterferenceMeter::measure(const std::vector<int>& moving, const std::vector<char>& present,
                                            const std::vector<Vec3>& legs, double stopAbove) const {
  std::vector<char> isMoving(as_.parts.size(), 0);
  for (int m : moving) isMoving[m] = 1;
  StepInterference out;
  for (int m : moving)
    for (int s = 0; s < static_cast<int>(as_.parts.size()); ++s) {
      if (!present[s] || isMoving[s]) continue;
      const double d = pairDepth(m, s, legs, true, stopAbove);
      if (d > out.depth) out = {d, m, s};
      if (out.depth > stopAbove) return out;
    }
  return out;
}

std::vector<std::vector<char>> partsPresentPerStep(const PlanResult& plan, const PartitionTree& tree, int partCount) {
  std::set<int> removed;
  std::vector<std::vector<char>> out;
  for (const SequenceStep& s : plan.sequence) {
    const PartitionNode& x = tree.node(s.partition);
    std::vector<char> present(partCount, 0);
    for (int q : tree.node(x.parent).parts)
      if (!std::binary_search(x.parts.begin(), x.parts.end(), q) &&
          !removed.count(tree.childOfAncestorContaining(x.parent, tree.leafOf(q))))
        present[q] = 1;
    out.push_back(std::move(present));
    removed.insert(s.partition);
  }
  return out;
}

std::vector<StepInterference> InterferenceMeter::measurePlan(const PlanResult& plan, const PartitionTree& tree,
                                                             double stopAbove) const {
  const auto present = partsPresentPerStep(plan, tree, static_cast<int>(as_.parts.size()));
  std::vector<StepInterference> out;
  for (std::size_t i = 0; i < plan.sequence.size(); ++i)
    out.push_back(
        measure(tree.node(plan.sequence[i].partition).parts, present[i], plan.sequence[i].action.path(delta_), stopAbove));
  return out;
}

std::string interferenceText(const StepInterference& s, const Assembly& as) {
  if (s.withPart < 0) return "no interference with the original meshes";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", s.depth);
  return std::string(buf) + " into " + as.parts[s.withPart].name + " (" + as.parts[s.movingPart].name + ")";
}

}  // namespace dismantle
