#include "gpu_scene.h"

#include <Eigen/Geometry>
#include <sstream>

#include "engine/preprocess/stages.h"

namespace dismantle::gputest {
namespace {

Mesh boxMesh(const Vec3& lo, const Vec3& hi) {
  Mesh m;
  for (int k = 0; k < 8; ++k) m.vertices.push_back(Vec3(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z()));
  // outward-facing quads, two triangles each
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    m.triangles.push_back(Tri{static_cast<std::uint32_t>(f[0]), static_cast<std::uint32_t>(f[1]), static_cast<std::uint32_t>(f[2])});
    m.triangles.push_back(Tri{static_cast<std::uint32_t>(f[0]), static_cast<std::uint32_t>(f[2]), static_cast<std::uint32_t>(f[3])});
  }
  return m;
}

Mesh tetraMesh(double s) {
  Mesh m;
  m.vertices = {Vec3(s, s, s), Vec3(s, -s, -s), Vec3(-s, s, -s), Vec3(-s, -s, s)};
  m.triangles = {Tri{0, 1, 2}, Tri{0, 3, 1}, Tri{0, 2, 3}, Tri{1, 3, 2}};
  return m;
}

}  // namespace

Assembly randomAssembly(std::mt19937_64& rng, int maxParts) {
  std::uniform_int_distribution<int> count(2, maxParts);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int n = count(rng);
  std::vector<RawPart> raw;
  // A few shared meshes, so that part groups have several members (translation-invariant C-space).
  const Mesh shared[3] = {boxMesh(Vec3(0, 0, 0), Vec3(1, 1, 1)), boxMesh(Vec3(0, 0, 0), Vec3(1.5, 0.5, 0.8)), tetraMesh(0.5)};
  for (int p = 0; p < n; ++p) {
    RawPart r;
    r.name = "part" + std::to_string(p);
    // On a 3×3×3 lattice of pitch 1.1 with jitter: gaps of ~0.1, some touching, some overlapping.
    const int cell = static_cast<int>(u01(rng) * 27) % 27;
    const Vec3 base(1.1 * (cell % 3), 1.1 * ((cell / 3) % 3), 1.1 * (cell / 9));
    const Vec3 jitter(0.15 * (u01(rng) - 0.5), 0.15 * (u01(rng) - 0.5), 0.15 * (u01(rng) - 0.5));
    const double kind = u01(rng);
    if (kind < 0.5) {
      r.mesh = shared[static_cast<int>(u01(rng) * 3) % 3];
    } else if (kind < 0.8) {
      const Vec3 size(0.3 + 0.7 * u01(rng), 0.3 + 0.7 * u01(rng), 0.3 + 0.7 * u01(rng));
      r.mesh = boxMesh(Vec3::Zero(), size);
    } else {
      r.mesh = tetraMesh(0.3 + 0.3 * u01(rng));
    }
    if (u01(rng) < 0.3) {
      const Vec3 axis = Vec3(u01(rng) - 0.5, u01(rng) - 0.5, u01(rng) - 0.5 + 1e-3).normalized();
      r.R = Eigen::AngleAxisd(u01(rng) * 3.0, axis).toRotationMatrix();
    }
    r.t = base + jitter;
    raw.push_back(std::move(r));
  }
  Assembly as = buildAssembly(std::move(raw), "random-scene", "memory");
  if (u01(rng) < 0.4) as.parts[0].fixed = true;
  return as;
}

StaticInfo runBlockingOnly(const Assembly& as, const PreprocessParams& params,
                           const std::function<void(const Assembly&, StaticInfo&, TaskContext&)>& blocking) {
  PreprocessStages s;
  s.shrink = [](const Assembly& a, const PreprocessParams&, TaskContext&) {
    std::vector<Mesh> shapes;
    for (const PartGroup& g : a.groups) shapes.push_back(g.shape);
    return shapes;
  };
  s.contacts = [](const Assembly&, double, TaskContext&) { return std::vector<std::pair<int, int>>{}; };
  s.directions = prepareActions;
  s.blocking = blocking;
  s.unities = [](const StaticInfo&) { return std::vector<std::pair<int, int>>{}; };
  NullTaskContext ctx;
  return runPipeline(as, params, ctx, "test", s, "test");
}

std::string firstDifference(const StaticInfo& e, const StaticInfo& a) {
  std::ostringstream out;
  if (e.actions.size() != a.actions.size()) return "different part counts";
  for (std::size_t p = 0; p < e.actions.size(); ++p) {
    const PartActions& x = e.actions[p];
    const PartActions& y = a.actions[p];
    if (x.singular.size() != y.singular.size() || x.dual.size() != y.dual.size())
      return "part " + std::to_string(p) + ": different action counts";
    for (std::size_t k = 0; k < x.singular.size(); ++k) {
      const auto& bx = x.singular[k].blockers;
      const auto& by = y.singular[k].blockers;
      for (std::size_t i = 0; i < std::max(bx.size(), by.size()); ++i) {
        if (i >= bx.size() || i >= by.size() || bx[i].part != by[i].part || bx[i].mask != by[i].mask) {
          out << "part " << p << " S" << k << " blocker #" << i << ": expected ";
          if (i < bx.size()) out << "part " << bx[i].part << " mask " << std::hex << bx[i].mask << std::dec;
          else out << "none";
          out << ", got ";
          if (i < by.size()) out << "part " << by[i].part << " mask " << std::hex << by[i].mask << std::dec;
          else out << "none";
          return out.str();
        }
      }
    }
    for (std::size_t k = 0; k < x.dual.size(); ++k) {
      const auto& px = x.dual[k].primaryBlockers;
      const auto& py = y.dual[k].primaryBlockers;
      for (std::size_t i = 0; i < std::max(px.size(), py.size()); ++i)
        if (i >= px.size() || i >= py.size() || px[i].part != py[i].part || px[i].firstBlockedStop != py[i].firstBlockedStop) {
          out << "part " << p << " D" << k << " primary blocker #" << i << ": expected ";
          if (i < px.size()) out << "part " << px[i].part << " stop " << px[i].firstBlockedStop;
          else out << "none";
          out << ", got ";
          if (i < py.size()) out << "part " << py[i].part << " stop " << py[i].firstBlockedStop;
          else out << "none";
          return out.str();
        }
      const auto& sx = x.dual[k].secondaryBlockers;
      const auto& sy = y.dual[k].secondaryBlockers;
      for (std::size_t i = 0; i < std::max(sx.size(), sy.size()); ++i) {
        bool same = i < sx.size() && i < sy.size() && sx[i].part == sy[i].part && sx[i].stops.size() == sy[i].stops.size();
        for (std::size_t r = 0; same && r < sx[i].stops.size(); ++r)
          same = sx[i].stops[r].first == sy[i].stops[r].first && sx[i].stops[r].last == sy[i].stops[r].last;
        if (!same) {
          out << "part " << p << " D" << k << " secondary blocker #" << i << ": ";
          auto show = [&](const std::vector<SecondaryBlocker>& v) {
            if (i >= v.size()) return void(out << "none");
            out << "part " << v[i].part << " stops";
            for (const StopRange& r : v[i].stops) out << " [" << r.first << "," << r.last << "]";
          };
          out << "expected ";
          show(sx);
          out << ", got ";
          show(sy);
          return out.str();
        }
      }
    }
  }
  return {};
}

std::size_t relationCount(const StaticInfo& info) {
  std::size_t n = 0;
  for (const PartActions& a : info.actions) {
    for (const SingularAction& s : a.singular) n += s.blockers.size();
    for (const DualAction& d : a.dual) n += d.primaryBlockers.size() + d.secondaryBlockers.size();
  }
  return n;
}

}  // namespace dismantle::gputest
