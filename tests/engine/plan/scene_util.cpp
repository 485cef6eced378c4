#include "scene_util.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>

#include "engine/core/error.h"
#include "engine/geometry/sweep.h"
#include "engine/plan/blocking_index.h"

namespace dismantle::test {

Mesh boxesMesh(const std::vector<BoxSpec>& boxes) {
  Mesh m;
  for (const BoxSpec& b : boxes) {
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    for (int k = 0; k < 8; ++k)
      m.vertices.emplace_back((k & 1) ? b.hi.x() : b.lo.x(), (k & 2) ? b.hi.y() : b.lo.y(), (k & 4) ? b.hi.z() : b.lo.z());
    const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (auto& q : f) {
      m.triangles.push_back({base + q[0], base + q[1], base + q[2]});
      m.triangles.push_back({base + q[0], base + q[2], base + q[3]});
    }
  }
  return m;
}

Assembly buildScene(const std::vector<PartSpec>& parts) {
  std::vector<RawPart> raw;
  for (const PartSpec& p : parts) raw.push_back({p.name, boxesMesh(p.boxes), Mat3::Identity(), Vec3::Zero()});
  Assembly as = buildAssembly(std::move(raw), "scene", "memory");
  for (std::size_t i = 0; i < parts.size(); ++i) as.parts[i].fixed = parts[i].fixed;
  return as;
}

namespace {

std::vector<Vec3> worldAxes() {
  return {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()};
}

std::vector<StopRange> runs(const std::vector<bool>& hit) {
  std::vector<StopRange> r;
  for (int k = 0; k < static_cast<int>(hit.size()); ++k) {
    if (!hit[k]) continue;
    if (!r.empty() && r.back().last == k - 1) r.back().last = k;
    else r.push_back({k, k});
  }
  return r;
}

}  // namespace

StaticInfo sweepStaticInfo(const Assembly& as, int res, int stops, double fovDeg) {
  StaticInfo info;
  info.params.sigma = 0;
  info.params.res = res;
  info.params.stops = stops;
  info.params.fovDeg = fovDeg;
  info.diameter = as.diameter;
  info.delta = as.diameter / stops;
  const int n = static_cast<int>(as.parts.size());
  for (const Part& p : as.parts) {
    info.fixed.push_back(p.fixed || p.separator);
    info.separator.push_back(p.separator);
  }
  for (const PartGroup& g : as.groups) info.shrunkShapes.push_back(g.shape);
  std::vector<SweepShape> shapes;
  for (const Part& p : as.parts) shapes.emplace_back(as.groups[p.group].shape, p.offset);
  info.actions.resize(n);
  for (int i = 0; i < n; ++i) {
    if (info.fixed[i]) continue;
    PartActions& pa = info.actions[i];
    pa.directions = worldAxes();
    for (const Vec3& d : worldAxes()) {
      SingularAction sa{d, {}};
      for (int j = 0; j < n; ++j) {
        if (j == i) continue;
        SampleMask mask = 0;
        for (int k = 0; k < res * res; ++k)
          if (sweepHits(shapes[i], shapes[j], singularSampleDir(d, res, fovDeg, k), SweepExtent::Ray)) mask |= SampleMask{1} << k;
        if (mask) sa.blockers.push_back({j, mask});
      }
      pa.singular.push_back(sa);
    }
    for (const Vec3& p : worldAxes())
      for (const Vec3& s : worldAxes()) {
        if (p.dot(s) != 0) continue;
        DualAction da{p, s, {}, {}};
        int deadFrom = stops;  // stops at or beyond a fixed primary blocker are unreachable for good
        for (int j = 0; j < n; ++j) {
          if (j == i) continue;
          if (auto t = firstContact(shapes[i], shapes[j], p, SweepExtent::Ray)) {
            const int f = std::max(1, static_cast<int>(std::ceil(*t / info.delta)));
            da.primaryBlockers.push_back({j, f});
            if (info.fixed[j]) deadFrom = std::min(deadFrom, f);
          }
        }
        std::vector<std::vector<bool>> hit(n, std::vector<bool>(stops, false));
        for (int k = 0; k < deadFrom; ++k) {
          const SweepShape at = shapes[i].translated(p * (k * info.delta));
          for (int j = 0; j < n; ++j)
            if (j != i && sweepHits(at, shapes[j], s, SweepExtent::Ray)) hit[j][k] = true;
        }
        for (int j = 0; j < n; ++j) {
          auto r = runs(hit[j]);
          if (!r.empty()) da.secondaryBlockers.push_back({j, r});
        }
        pa.dual.push_back(da);
      }
  }
  // Unities: no action of A frees it from B alone, and none of B frees it from A.
  auto freesFrom = [&](int a, int b) {
    for (const SingularAction& sa : info.actions[a].singular) {
      bool blocked = false;
      for (const auto& bl : sa.blockers) blocked = blocked || (bl.part == b && bl.mask == fullMask(res));
      if (!blocked) return true;
    }
    for (const DualAction& da : info.actions[a].dual) {
      int f = stops;
      for (const auto& pb : da.primaryBlockers)
        if (pb.part == b) f = pb.firstBlockedStop;
      std::vector<bool> cov(stops, false);
      for (const auto& sb : da.secondaryBlockers)
        if (sb.part == b)
          for (const auto& r : sb.stops)
            for (int k = r.first; k <= r.last; ++k) cov[k] = true;
      for (int k = 0; k < f; ++k)
        if (!cov[k]) return true;
    }
    return false;
  };
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (!freesFrom(a, b) && !freesFrom(b, a)) info.unities.push_back({a, b});
  return info;
}

std::string replayCollision(const Planner& planner, const PlanResult& plan) {
  const PartitionTree& tree = planner.tree();
  const PartShapes& shapes = planner.shapes();
  std::set<int> removed;
  for (const SequenceStep& s : plan.sequence) {
    const PartitionNode& x = tree.node(s.partition);
    const int parent = x.parent;
    const std::vector<Vec3> legs = s.action.path(planner.info().delta);
    for (int q : tree.node(parent).parts) {
      if (std::binary_search(x.parts.begin(), x.parts.end(), q)) continue;
      if (removed.count(tree.childOfAncestorContaining(parent, tree.leafOf(q)))) continue;
      for (int i : x.parts)
        if (pathHits(shapes.shape(i), shapes.shape(q), legs))
          return "step " + std::to_string(s.partition) + " (" + planner.assembly().parts[i].name + ") hits " +
                 planner.assembly().parts[q].name;
    }
    removed.insert(s.partition);
  }
  return {};
}

int partitionOf(const Planner& p, const std::string& partName) {
  auto id = p.partitionByPartName(partName);
  if (!id) throw std::runtime_error("no part " + partName);
  // The leaf, or the outermost fused partition under P0 that holds it.
  int x = *id;
  return x;
}

SyntheticScene rowOfCubes(int n, int fixedCount, const std::string& prefix, int stops) {
  std::vector<PartSpec> specs;
  for (int i = 0; i < n; ++i) {
    const double x = 2.0 * i;
    specs.push_back({prefix + std::to_string(i), {{Vec3(x, 0, 0), Vec3(x + 1, 1, 1)}}, i < fixedCount});
  }
  SyntheticScene s{buildScene(specs), {}};
  StaticInfo& info = s.info;
  info.params.res = 3;
  info.params.stops = stops;
  info.diameter = s.as.diameter;
  info.delta = info.diameter / info.params.stops;
  for (const Part& p : s.as.parts) {
    info.fixed.push_back(p.fixed);
    info.separator.push_back(false);
  }
  info.actions.resize(n);
  return s;
}

SyntheticScene randomSynthetic(int n, std::mt19937& rng, int fixedCount) {
  SyntheticScene s = rowOfCubes(n, fixedCount, "p", 40);
  StaticInfo& info = s.info;
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> part(0, n - 1), stop(0, info.params.stops - 1), f(1, info.params.stops);
  const std::vector<Vec3> dirs = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()};
  const double p = std::min(0.9, 3.0 / n);
  for (int i = 0; i < n; ++i) {
    if (info.fixed[i]) continue;
    PartActions& pa = info.actions[i];
    for (const Vec3& d : dirs) {
      if (u(rng) < 0.15) continue;  // not every part has every action: composites intersect
      SingularAction sa{d, {}};
      for (int j = 0; j < n; ++j)
        if (j != i && u(rng) < p) {
          const SampleMask m = u(rng) < 0.6 ? fullMask(3) : (SampleMask(rng()) & fullMask(3));
          if (m) sa.blockers.push_back({j, m});
        }
      pa.singular.push_back(sa);
    }
    for (int k = 0; k < 2; ++k) {
      DualAction da{dirs[k], dirs[2], {}, {}};
      for (int j = 0; j < n; ++j) {
        if (j == i) continue;
        if (u(rng) < p) da.primaryBlockers.push_back({j, f(rng)});
        if (u(rng) < 2 * p) {
          std::vector<StopRange> r;
          int at = stop(rng);
          while (at < info.params.stops) {
            const int len = 1 + static_cast<int>(u(rng) * 8);
            r.push_back({at, std::min(info.params.stops - 1, at + len - 1)});
            at += len + 1 + static_cast<int>(u(rng) * 10);
          }
          da.secondaryBlockers.push_back({j, r});
        }
      }
      pa.dual.push_back(da);
    }
  }
  for (int k = 0; k < n / 8; ++k) {
    int a = part(rng), b = part(rng);
    if (a == b) continue;
    info.unities.push_back({std::min(a, b), std::max(a, b)});
  }
  std::sort(info.unities.begin(), info.unities.end());
  info.unities.erase(std::unique(info.unities.begin(), info.unities.end()), info.unities.end());
  return s;
}

NestedProblem::NestedProblem(std::mt19937& rng, int required)
    : s(randomSynthetic(10 + static_cast<int>(rng() % 20), rng, 1)), p(s.as, s.info) {
  for (int g = 0; g < 3; ++g) {
    const auto roots = p.tree().node(PartitionTree::kRoot).children;
    if (roots.size() < 4) break;
    std::vector<int> pick;
    for (int k = 0; k < 2 + static_cast<int>(rng() % 3); ++k) pick.push_back(roots[rng() % roots.size()]);
    std::sort(pick.begin(), pick.end());
    pick.erase(std::unique(pick.begin(), pick.end()), pick.end());
    if (pick.size() < 2) continue;
    try {
      p.fuse(pick);
    } catch (const Error&) {
    }
  }
  for (int k = 0; k < required; ++k) {
    const int q = static_cast<int>(rng() % s.as.parts.size());
    if (!s.info.fixed[q]) p.setRequired(p.tree().leafOf(q), true);
  }
}

ExplosionView obliqueView() {
  const Vec3 forward = Vec3(-0.55, -0.65, -0.52).normalized();  // eye to target
  const Vec3 right = forward.cross(Vec3::UnitZ()).normalized();
  return {right, right.cross(forward)};
}

}  // namespace dismantle::test
