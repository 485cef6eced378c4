#pragma once
// Interference of plan steps with the ORIGINAL meshes (SPEC §3.2). Blocking relations are computed
// on shrunk meshes (§3.3.4), so a step they call free may still pass the real parts through each
// other; this says how deep: the largest penetration (engine/geometry/penetration.h) of a moving
// part into a part still present, over the step's whole motion (singular sample, dual
// primary-then-secondary leg, extended polyline), and which pair gives it. A pair whose exact
// sweep of the originals (engine/geometry/sweep.h) is clear interferes by exactly 0.
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/geometry/penetration.h"
#include "engine/geometry/sweep.h"
#include "engine/plan/partition_tree.h"
#include "engine/plan/plan_types.h"
#include "engine/preprocess/static_info.h"

namespace dismantle {

struct StepInterference {
  double depth = 0;     // model units; 0 when the originals are clear (or only touch)
  int movingPart = -1;  // the pair giving it (-1 when depth is 0)
  int withPart = -1;
  bool operator==(const StepInterference&) const = default;
};

class InterferenceMeter {
 public:
  // The originals as preprocessing saw them (cracks closed with the info's crack tolerance). The
  // walk step is τ/16 and edges are sampled every τ/8, so the depth reported is at most τ/8 (or
  // 6% of the depth, when more) below the truth and never above it; with the tolerance off, τ is
  // taken as 0.008·L for this.
  // `tolerance` >= 0 replaces the info's τ (e.g. `plan --tolerance`; +inf = off). The assembly
  // must outlive the meter.
  InterferenceMeter(const Assembly& as, const StaticInfo& info, double tolerance = -1);
  ~InterferenceMeter();

  double tolerance() const { return tolerance_; }  // τ (+inf when off)
  double precision() const { return precision_; }  // how far below the truth a depth may be
  // Interference of parts `moving` along `legs` (the last to infinity) with the parts marked
  // present (moving parts are skipped). Results per pair are memoised (thread-safe).
  // With stopAbove finite, a pair deeper than that stops early: its depth is then only some value
  // above stopAbove (enough to tell "over τ").
  StepInterference measure(const std::vector<int>& moving, const std::vector<char>& present, const std::vector<Vec3>& legs,
                           double stopAbove = kNoStop) const;
  // Per step of plan.sequence, in order, against partsPresentPerStep.
  std::vector<StepInterference> measurePlan(const PlanResult& plan, const PartitionTree& tree,
                                            double stopAbove = kNoStop) const;
  // Pair penetration of one part moving along legs against another (memoised); with toInfinity
  // false the path ends with its last leg.
  double pairDepth(int moving, int still, const std::vector<Vec3>& legs, bool toInfinity = true,
                   double stopAbove = kNoStop) const;
  static constexpr double kNoStop = std::numeric_limits<double>::infinity();

 private:
  const Assembly& as_;
  double delta_ = 0;  // Δ of the dual chains
  double tolerance_ = 0, precision_ = 0;
  std::vector<std::unique_ptr<DepthSolid>> solids_;  // per group, group frame
  std::vector<SweepShape> sweeps_;                   // per part, world
  mutable std::mutex mutex_;
  struct Memo {
    double depth = 0;
    bool exact = true;  // false: stopped early above `depth`'s stopAbove
  };
  mutable std::map<std::tuple<int, int, bool, std::vector<double>>, Memo> memo_;
};

// Per step of plan.sequence, the parts the planner tested it against (§3.4.1.1): the rest of its
// parent partition, less the partitions removed before it.
std::vector<std::vector<char>> partsPresentPerStep(const PlanResult& plan, const PartitionTree& tree, int partCount);

// "5.0 mm into crosshead"-style text for a step above the tolerance (units as the model's).
std::string interferenceText(const StepInterference& s, const Assembly& as);

}  // namespace dismantle
