// Direction sets and prepared removal actions per part (SPEC §3.4, thesis §3.3.5.2–3).
#include "engine/preprocess/directions.h"

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <set>

#include "engine/core/error.h"
#include "engine/preprocess/stages.h"

namespace dismantle {
namespace {

bool sameDirection(const Vec3& a, const Vec3& b) {
  // Angle below the tolerance, measured robustly for tiny angles via the cross product.
  return a.dot(b) > 0 && a.cross(b).norm() <= std::sin(kDirectionAngleTolerance);
}

bool perpendicular(const Vec3& a, const Vec3& b) { return std::abs(a.dot(b)) <= std::sin(kDirectionAngleTolerance); }

// Appends d unless an equal direction is present; returns its index either way.
int addDirection(std::vector<Vec3>& dirs, const Vec3& d) {
  for (std::size_t k = 0; k < dirs.size(); ++k)
    if (sameDirection(dirs[k], d)) return static_cast<int>(k);
  dirs.push_back(d);
  return static_cast<int>(dirs.size()) - 1;
}

// Every ordered perpendicular pair of the given direction indices, p outer, s inner.
void addPerpendicularPairs(const std::vector<int>& members, const std::vector<Vec3>& dirs,
                           std::set<std::pair<int, int>>& seen, std::vector<std::pair<int, int>>& duals) {
  for (int p : members)
    for (int s : members)
      if (p != s && perpendicular(dirs[p], dirs[s]) && seen.insert({p, s}).second) duals.emplace_back(p, s);
}

}  // namespace

DirectionSet buildDirectionSet(const Mat3& principalAxes, const std::vector<Vec3>& extraDirections) {
  DirectionSet set;
  std::vector<int> world, principal, user;
  for (int a = 0; a < 3; ++a)
    for (double sign : {1.0, -1.0}) world.push_back(addDirection(set.directions, sign * Vec3::Unit(a)));
  for (int a = 0; a < 3; ++a)
    for (double sign : {1.0, -1.0})
      principal.push_back(addDirection(set.directions, sign * principalAxes.col(a).normalized()));
  for (const Vec3& d : extraDirections) {
    const std::size_t before = set.directions.size();
    const int k = addDirection(set.directions, d.normalized());
    if (set.directions.size() > before) user.push_back(k);
  }

  std::set<std::pair<int, int>> seen;
  addPerpendicularPairs(world, set.directions, seen, set.duals);      // §3.3.5.3: 24 from ±x, ±y, ±z
  addPerpendicularPairs(principal, set.directions, seen, set.duals);  // and 24 from the principal axes
  for (int u : user)
    for (int d = 0; d < static_cast<int>(set.directions.size()); ++d) {
      if (d == u || !perpendicular(set.directions[u], set.directions[d])) continue;
      if (seen.insert({u, d}).second) set.duals.emplace_back(u, d);
      if (seen.insert({d, u}).second) set.duals.emplace_back(d, u);
    }
  return set;
}

FixedParts resolveFixedParts(const Assembly& as, const PreprocessParams& params) {
  FixedParts f;
  f.fixed.assign(as.parts.size(), false);
  f.separator.assign(as.parts.size(), false);
  for (const Part& p : as.parts) {
    f.separator[p.index] = p.separator;
    f.fixed[p.index] = p.fixed || p.separator;
  }
  auto lookup = [&](const std::string& name, const char* option) {
    std::optional<int> k = as.findPart(name);
    if (!k) throw InputError(as.file, std::string("no part named '") + name + "' (given to " + option + ")");
    return *k;
  };
  for (const std::string& name : params.fixed) f.fixed[lookup(name, "--fixed")] = true;
  for (const std::string& name : params.separators) {
    const int k = lookup(name, "--separator");
    f.fixed[k] = f.separator[k] = true;  // a separator is a fixed part (§3.3.1)
  }
  return f;
}

void prepareActions(const Assembly& as, const PreprocessParams& params, StaticInfo& info) {
  FixedParts f = resolveFixedParts(as, params);
  info.fixed = std::move(f.fixed);
  info.separator = std::move(f.separator);
  info.actions.assign(as.parts.size(), PartActions{});
  std::map<int, DirectionSet> byGroup;  // principal axes are per group, so the set is too
  for (const Part& p : as.parts) {
    if (info.fixed[p.index]) continue;  // §3.3.1: fixed parts are never removed
    auto it = byGroup.find(p.group);
    if (it == byGroup.end())
      it = byGroup.emplace(p.group, buildDirectionSet(as.groups[p.group].principalAxes, params.extraDirections)).first;
    const DirectionSet& set = it->second;
    PartActions& a = info.actions[p.index];
    a.directions = set.directions;
    a.singular.resize(set.directions.size());
    for (std::size_t k = 0; k < set.directions.size(); ++k) a.singular[k].dir = set.directions[k];
    a.dual.resize(set.duals.size());
    for (std::size_t k = 0; k < set.duals.size(); ++k) {
      a.dual[k].primary = set.directions[set.duals[k].first];
      a.dual[k].secondary = set.directions[set.duals[k].second];
    }
  }
}

}  // namespace dismantle
