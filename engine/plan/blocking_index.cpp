#include "engine/plan/blocking_index.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "engine/core/error.h"

namespace dismantle {

Vec3 singularSampleDir(const Vec3& d, int res, double fovDeg, int k) {
  const double h = std::tan(fovDeg * 3.14159265358979323846 / 360.0);
  int axis = 0;  // world axis least aligned with d, lowest index on ties
  for (int a = 1; a < 3; ++a)
    if (std::abs(d[a]) < std::abs(d[axis])) axis = a;
  const Vec3 e = Vec3::Unit(axis);
  const Vec3 u = e.cross(d).normalized();
  const Vec3 w = d.cross(u);
  const int i = k % res, j = k / res;
  const double a = (2.0 * i + 1.0) / res - 1.0, b = (2.0 * j + 1.0) / res - 1.0;
  return (d + h * a * u + h * b * w).normalized();
}

BlockingIndex::BlockingIndex(const Assembly& as, const StaticInfo& info) : as_(&as), info_(&info) {
  const int n = static_cast<int>(as.parts.size());
  if (static_cast<int>(info.actions.size()) != n)
    throw Error("static information describes " + std::to_string(info.actions.size()) + " parts, the model has " +
                std::to_string(n));
  keys_.resize(n);
  sortedKeys_.resize(n);
  secOrder_.resize(n);
  secFirst_.resize(n);
  boxes_.resize(n);
  std::vector<std::vector<int>> blocks(n);  // blocks[q] = parts i that q blocks
  for (int i = 0; i < n; ++i) {
    boxes_[i] = as.partBox(i);
    const PartActions& pa = info.actions[i];
    for (int s = 0; s < static_cast<int>(pa.singular.size()); ++s) {
      keys_[i].push_back({singularKey(pa.singular[s].dir), s});
      for (const auto& b : pa.singular[s].blockers) blocks[b.part].push_back(i);
    }
    secOrder_[i].resize(pa.dual.size());
    secFirst_[i].resize(pa.dual.size());
    for (int d = 0; d < static_cast<int>(pa.dual.size()); ++d) {
      const DualAction& da = pa.dual[d];
      keys_[i].push_back({dualKey(da.primary, da.secondary), d});
      for (const auto& b : da.primaryBlockers) blocks[b.part].push_back(i);
      auto& order = secOrder_[i][d];
      order.resize(da.secondaryBlockers.size());
      std::iota(order.begin(), order.end(), 0u);
      auto first = [&](std::uint32_t k) {
        const auto& st = da.secondaryBlockers[k].stops;
        return st.empty() ? info.params.stops : st.front().first;
      };
      std::stable_sort(order.begin(), order.end(), [&](auto x, auto y) { return first(x) < first(y); });
      for (auto k : order) secFirst_[i][d].push_back(first(k));
      for (const auto& b : da.secondaryBlockers) blocks[b.part].push_back(i);
    }
    sortedKeys_[i] = keys_[i];
    std::sort(sortedKeys_[i].begin(), sortedKeys_[i].end(),
              [](const PartActionRef& a, const PartActionRef& b) { return a.key < b.key; });
  }
  watchStart_.assign(n + 1, 0);
  for (int q = 0; q < n; ++q) {
    auto& v = blocks[q];
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    watchStart_[q + 1] = watchStart_[q] + static_cast<int>(v.size());
  }
  watchers_.reserve(watchStart_[n]);
  for (int q = 0; q < n; ++q) watchers_.insert(watchers_.end(), blocks[q].begin(), blocks[q].end());
}

std::optional<int> BlockingIndex::find(int part, const ActionKey& key) const {
  const auto& v = sortedKeys_[part];
  auto it = std::lower_bound(v.begin(), v.end(), key, [](const PartActionRef& a, const ActionKey& k) { return a.key < k; });
  if (it == v.end() || !(it->key == key)) return std::nullopt;
  return it->index;
}

Vec3 BlockingIndex::sampleDir(const Vec3& d, int k) const {
  return singularSampleDir(d, info_->params.res, info_->params.fovDeg, k);
}

}  // namespace dismantle
