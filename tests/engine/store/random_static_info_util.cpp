#include "random_static_info_util.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <set>

namespace dismantle::testing {
namespace {

int uniform(std::mt19937_64& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

// Mostly ordinary values, sometimes the ones a lossy encoding would get wrong.
double awkward(std::mt19937_64& rng) {
  switch (uniform(rng, 0, 9)) {
    case 0: return -0.0;
    case 1: return std::numeric_limits<double>::denorm_min() * uniform(rng, 1, 1000);
    case 2: return std::nextafter(1.0, 2.0);
    case 3: return 1e300 * (uniform(rng, 0, 1) ? 1 : -1);
    case 4: return 0.1 + 0.2;
    default: return std::uniform_real_distribution<double>(-100, 100)(rng);
  }
}

Vec3 randomVec(std::mt19937_64& rng) { return {awkward(rng), awkward(rng), awkward(rng)}; }

Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec3 v(g(rng), g(rng), g(rng));
  return v.norm() > 1e-6 ? v.normalized() : Vec3::UnitX();
}

std::string randomString(std::mt19937_64& rng) {
  std::string s;
  const int n = uniform(rng, 0, 12);
  for (int k = 0; k < n; ++k) s.push_back(static_cast<char>(uniform(rng, 0, 255)));  // NULs and UTF-8 bytes too
  return s;
}

// k distinct ascending part indices from [0, n) without self.
std::vector<int> someParts(std::mt19937_64& rng, int n, int self, int k) {
  std::set<int> s;
  for (int t = 0; t < 4 * k; ++t)
    if (int p = uniform(rng, 0, n - 1); p != self && static_cast<int>(s.size()) < k) s.insert(p);
  return {s.begin(), s.end()};
}

std::vector<std::pair<int, int>> somePairs(std::mt19937_64& rng, int n, int k) {
  std::set<std::pair<int, int>> s;
  if (n < 2) return {};
  for (int t = 0; t < k; ++t) {
    int i = uniform(rng, 0, n - 2);
    s.insert({i, uniform(rng, i + 1, n - 1)});
  }
  return {s.begin(), s.end()};
}

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool sameBits(const Vec3& a, const Vec3& b) { return sameBits(a.x(), b.x()) && sameBits(a.y(), b.y()) && sameBits(a.z(), b.z()); }

}  // namespace

StaticInfo randomStaticInfo(std::mt19937_64& rng, int maxParts) {
  StaticInfo info;
  PreprocessParams& p = info.params;
  p.sigma = std::uniform_real_distribution<double>(0, 0.49)(rng);
  p.lambda = uniform(rng, 0, 1000);
  p.crackTolerance = std::uniform_real_distribution<double>(0, 0.01)(rng);
  p.tolerance = rng() % 4 == 0 ? PreprocessParams::kToleranceOff : std::uniform_real_distribution<double>(0, 10)(rng);
  p.fovDeg = std::uniform_real_distribution<double>(0, 89)(rng);
  p.res = 2 * uniform(rng, 0, 3) + 1;
  p.contactD = std::uniform_real_distribution<double>(0, 1)(rng);
  p.stops = uniform(rng, 0, 3) == 0 ? 65535 : uniform(rng, 1, 300);
  for (int k = uniform(rng, 0, 3); k > 0; --k) p.fixed.push_back(randomString(rng));
  for (int k = uniform(rng, 0, 2); k > 0; --k) p.separators.push_back(randomString(rng));
  for (int k = uniform(rng, 0, 3); k > 0; --k) p.extraDirections.push_back(randomUnit(rng) * awkward(rng) + Vec3(1e-3, 0, 0));
  p.backend = uniform(rng, 0, 1) ? "auto" : "cpu";
  info.modelHash = randomString(rng);
  info.modelFile = randomString(rng);
  info.backendUsed = uniform(rng, 0, 1) ? "cpu" : "cuda";
  info.diameter = std::abs(awkward(rng));
  info.delta = info.diameter / p.stops;

  const int n = uniform(rng, 0, maxParts);
  const int groups = std::max(1, uniform(rng, 1, std::max(1, n)));
  for (int g = 0; g < groups; ++g) {
    Mesh m;
    for (int v = uniform(rng, 0, 30); v > 0; --v) m.vertices.push_back(randomVec(rng));
    if (!m.vertices.empty())
      for (int t = uniform(rng, 0, 40); t > 0; --t) {
        auto vi = [&] { return static_cast<std::uint32_t>(uniform(rng, 0, static_cast<int>(m.vertices.size()) - 1)); };
        m.triangles.push_back({vi(), vi(), vi()});
      }
    info.shrunkShapes.push_back(std::move(m));
  }
  const SampleMask all = fullMask(p.res);
  for (int i = 0; i < n; ++i) {
    info.partNames.push_back(randomString(rng));
    info.partGroups.push_back(uniform(rng, 0, groups - 1));
    const bool separator = uniform(rng, 0, 5) == 0;
    info.separator.push_back(separator);
    info.fixed.push_back(separator || uniform(rng, 0, 5) == 0);
    PartActions a;
    if (!info.fixed.back()) {
      for (int k = uniform(rng, 0, 12); k > 0; --k) a.directions.push_back(randomUnit(rng));
      for (std::size_t k = 0; k < a.directions.size(); ++k) {
        SingularAction s;
        s.dir = uniform(rng, 0, 4) ? a.directions[k] : randomUnit(rng);  // usually one of the part's directions
        for (int b : someParts(rng, n, i, uniform(rng, 0, 6))) {
          SampleMask m = std::uniform_int_distribution<SampleMask>()(rng) & all;
          s.blockers.push_back({b, m ? m : SampleMask{1}});
        }
        a.singular.push_back(std::move(s));
      }
      for (int k = uniform(rng, 0, 10); k > 0; --k) {
        DualAction d;
        const int dn = static_cast<int>(a.directions.size());
        d.primary = dn && uniform(rng, 0, 3) ? a.directions[uniform(rng, 0, dn - 1)] : randomUnit(rng);
        d.secondary = dn && uniform(rng, 0, 3) ? a.directions[uniform(rng, 0, dn - 1)] : randomUnit(rng);
        for (int b : someParts(rng, n, i, uniform(rng, 0, 5)))
          d.primaryBlockers.push_back({b, uniform(rng, 0, 4) ? uniform(rng, 1, p.stops) : uniform(rng, 1, 1 << 30)});
        for (int b : someParts(rng, n, i, uniform(rng, 0, 5))) {
          SecondaryBlocker sb{b, {}};
          for (int s = uniform(rng, -1, 8); s < p.stops;) {  // random disjoint runs, adjacency allowed
            const int first = s + 1 + uniform(rng, 0, 20);
            if (first >= p.stops) break;
            const int last = std::min(p.stops - 1, first + uniform(rng, 0, 30));
            sb.stops.push_back({first, last});
            s = last;
          }
          d.secondaryBlockers.push_back(std::move(sb));
        }
        a.dual.push_back(std::move(d));
      }
    }
    info.actions.push_back(std::move(a));
  }
  info.contacts = somePairs(rng, n, uniform(rng, 0, 3 * n));
  info.unities = somePairs(rng, n, uniform(rng, 0, n));
  for (int k = uniform(rng, 0, 3); k > 0; --k) info.warnings.push_back(randomString(rng));
  return info;
}

std::string firstDifference(const StaticInfo& a, const StaticInfo& b) {
  const PreprocessParams &p = a.params, &q = b.params;
  if (!sameBits(p.sigma, q.sigma) || p.lambda != q.lambda || !sameBits(p.crackTolerance, q.crackTolerance) || !sameBits(p.tolerance, q.tolerance) || !sameBits(p.fovDeg, q.fovDeg) || p.res != q.res ||
      !sameBits(p.contactD, q.contactD) || p.stops != q.stops || p.fixed != q.fixed || p.separators != q.separators ||
      p.backend != q.backend || p.extraDirections.size() != q.extraDirections.size())
    return "params";
  for (std::size_t k = 0; k < p.extraDirections.size(); ++k)
    if (!sameBits(p.extraDirections[k], q.extraDirections[k])) return "params.extraDirections";
  if (a.modelHash != b.modelHash || a.modelFile != b.modelFile || a.backendUsed != b.backendUsed) return "strings";
  if (!sameBits(a.diameter, b.diameter) || !sameBits(a.delta, b.delta)) return "diameter/delta";
  if (a.partNames != b.partNames || a.partGroups != b.partGroups || a.fixed != b.fixed || a.separator != b.separator)
    return "per-part lists";
  if (a.shrunkShapes.size() != b.shrunkShapes.size()) return "shrunk shape count";
  for (std::size_t g = 0; g < a.shrunkShapes.size(); ++g) {
    const Mesh &m = a.shrunkShapes[g], &n = b.shrunkShapes[g];
    if (m.triangles != n.triangles || m.vertices.size() != n.vertices.size()) return "shrunk shape " + std::to_string(g);
    for (std::size_t v = 0; v < m.vertices.size(); ++v)
      if (!sameBits(m.vertices[v], n.vertices[v])) return "shrunk vertex";
  }
  if (a.contacts != b.contacts) return "contacts";
  if (a.unities != b.unities) return "unities";
  if (a.warnings != b.warnings) return "warnings";
  if (a.actions.size() != b.actions.size()) return "action count";
  for (std::size_t i = 0; i < a.actions.size(); ++i) {
    const PartActions &x = a.actions[i], &y = b.actions[i];
    const std::string where = "actions of part " + std::to_string(i);
    if (x.directions.size() != y.directions.size() || x.singular.size() != y.singular.size() || x.dual.size() != y.dual.size())
      return where;
    for (std::size_t k = 0; k < x.directions.size(); ++k)
      if (!sameBits(x.directions[k], y.directions[k])) return where + " directions";
    for (std::size_t k = 0; k < x.singular.size(); ++k) {
      const SingularAction &s = x.singular[k], &t = y.singular[k];
      if (!sameBits(s.dir, t.dir) || s.blockers.size() != t.blockers.size()) return where + " singular";
      for (std::size_t j = 0; j < s.blockers.size(); ++j)
        if (s.blockers[j].part != t.blockers[j].part || s.blockers[j].mask != t.blockers[j].mask) return where + " singular blockers";
    }
    for (std::size_t k = 0; k < x.dual.size(); ++k) {
      const DualAction &s = x.dual[k], &t = y.dual[k];
      if (!sameBits(s.primary, t.primary) || !sameBits(s.secondary, t.secondary) ||
          s.primaryBlockers.size() != t.primaryBlockers.size() || s.secondaryBlockers.size() != t.secondaryBlockers.size())
        return where + " dual";
      for (std::size_t j = 0; j < s.primaryBlockers.size(); ++j)
        if (s.primaryBlockers[j].part != t.primaryBlockers[j].part ||
            s.primaryBlockers[j].firstBlockedStop != t.primaryBlockers[j].firstBlockedStop)
          return where + " primary blockers";
      for (std::size_t j = 0; j < s.secondaryBlockers.size(); ++j) {
        const SecondaryBlocker &u = s.secondaryBlockers[j], &v = t.secondaryBlockers[j];
        if (u.part != v.part || u.stops.size() != v.stops.size()) return where + " secondary blockers";
        for (std::size_t r = 0; r < u.stops.size(); ++r)
          if (u.stops[r].first != v.stops[r].first || u.stops[r].last != v.stops[r].last) return where + " stop ranges";
      }
    }
  }
  return {};
}

}  // namespace dismantle::testing
