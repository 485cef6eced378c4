#pragma once
// Per-part blocking structures prepared once when the planner loads static information
// (§4.2.3.1: relations stay per part, partitions are products of base partitions). Holds the
// action keys of every part, the secondary blockers of every dual chain ordered by their first
// blocked stop (so a scan can stop at the first inaccessible stop), and the reverse relation
// "q blocks some action of i" used to wake only the partitions a removal can free.
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/plan/plan_types.h"
#include "engine/preprocess/static_info.h"

namespace dismantle {

struct PartActionRef {
  ActionKey key;
  int index = 0;  // into PartActions::singular or ::dual by key.type
};

class BlockingIndex {
 public:
  BlockingIndex(const Assembly& as, const StaticInfo& info);

  const StaticInfo& info() const { return *info_; }
  const Assembly& assembly() const { return *as_; }
  int partCount() const { return static_cast<int>(keys_.size()); }
  int res() const { return info_->params.res; }
  int stops() const { return info_->params.stops; }
  double delta() const { return info_->delta; }

  // The part's actions: singular ones first, then dual ones, in static-information order.
  const std::vector<PartActionRef>& actionsOf(int part) const { return keys_[part]; }
  // The index of the action with this key in the part's singular/dual list, if evaluated.
  std::optional<int> find(int part, const ActionKey& key) const;
  // Secondary blockers of dual `d` of `part`, as indices into DualAction::secondaryBlockers,
  // ascending first blocked stop; and that stop per entry (same order).
  const std::vector<std::uint32_t>& secondaryOrder(int part, int d) const { return secOrder_[part][d]; }
  const std::vector<int>& secondaryFirstStop(int part, int d) const { return secFirst_[part][d]; }
  // Parts i with q among the blockers of any action of i (ascending).
  std::pair<const int*, const int*> watchers(int q) const {
    return {watchers_.data() + watchStart_[q], watchers_.data() + watchStart_[q + 1]};
  }
  const Aabb& partBox(int part) const { return boxes_[part]; }

  // SPEC §3.6: direction of sample k = j·res + i of the frustum around unit d.
  Vec3 sampleDir(const Vec3& d, int k) const;

 private:
  const Assembly* as_;
  const StaticInfo* info_;
  std::vector<std::vector<PartActionRef>> keys_;        // per part, static order
  std::vector<std::vector<PartActionRef>> sortedKeys_;  // per part, by key
  std::vector<std::vector<std::vector<std::uint32_t>>> secOrder_;
  std::vector<std::vector<std::vector<int>>> secFirst_;
  std::vector<int> watchStart_, watchers_;
  std::vector<Aabb> boxes_;
};

// SPEC §3.6 as a free function: sample k of a res×res frustum of full angle fovDeg around unit d.
Vec3 singularSampleDir(const Vec3& d, int res, double fovDeg, int k);

}  // namespace dismantle
