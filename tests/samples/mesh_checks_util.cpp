#include "mesh_checks_util.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

namespace dismantle::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

Aabb triBox(const Mesh& m, const Tri& t) {
  Aabb b;
  for (auto k : t) b.extend(m.vertices[k]);
  return b;
}

Aabb intersect(const Aabb& a, const Aabb& b) { return Aabb{a.lo.cwiseMax(b.lo), a.hi.cwiseMin(b.hi)}; }

Aabb grown(const Aabb& b, double d) { return Aabb{b.lo.array() - d, b.hi.array() + d}; }

// Edge p-q crosses triangle (u, v, w) deeper than tol (see solidsOverlap).
bool edgeCrossesFace(const Vec3& p, const Vec3& q, const Vec3& u, const Vec3& v, const Vec3& w, double tol) {
  const Vec3 n = (v - u).cross(w - u);
  const double len = n.norm();
  if (len == 0) return false;
  const Vec3 nn = n / len;
  const double dp = nn.dot(p - u), dq = nn.dot(q - u);
  if (!((dp > tol && dq < -tol) || (dp < -tol && dq > tol))) return false;
  const Vec3 x = p + (q - p) * (dp / (dp - dq));
  const Vec3* c[3] = {&u, &v, &w};
  for (int e = 0; e < 3; ++e) {
    const Vec3& a = *c[e];
    const Vec3& b = *c[(e + 1) % 3];
    const Vec3 edge = b - a;
    const double inside = edge.cross(x - a).dot(nn) / edge.norm();
    if (inside <= tol) return false;
  }
  return true;
}

// Faces of b bucketed in a uniform grid over the region, so each edge of a meets only nearby faces.
bool edgesCrossFaces(const Mesh& a, const Mesh& b, const Aabb& region, double tol) {
  // Small pairs: one bucket (building the grid would cost more than it saves).
  const int kRes = a.triangles.size() * b.triangles.size() < 1'000'000 ? 1 : 16;
  const Vec3 size = (region.hi - region.lo).cwiseMax(Vec3::Constant(1e-12));
  auto cellRange = [&](const Aabb& box, int axis) {
    auto at = [&](double x) {
      const int c = static_cast<int>(std::floor((x - region.lo[axis]) / size[axis] * kRes));
      return std::clamp(c, 0, kRes - 1);
    };
    return std::pair<int, int>(at(box.lo[axis]), at(box.hi[axis]));
  };
  std::vector<std::vector<std::uint32_t>> grid(kRes * kRes * kRes);
  std::vector<Aabb> faceBox(b.triangles.size());
  for (std::size_t f = 0; f < b.triangles.size(); ++f) {
    faceBox[f] = triBox(b, b.triangles[f]);
    if (!faceBox[f].overlaps(region)) continue;
    const auto [x0, x1] = cellRange(faceBox[f], 0);
    const auto [y0, y1] = cellRange(faceBox[f], 1);
    const auto [z0, z1] = cellRange(faceBox[f], 2);
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) grid[(z * kRes + y) * kRes + x].push_back(static_cast<std::uint32_t>(f));
  }
  for (const Tri& t : a.triangles)
    for (int e = 0; e < 3; ++e) {
      const auto i = t[e], j = t[(e + 1) % 3];
      if (i > j) continue;  // each undirected edge once (closed meshes have both directions)
      Aabb eb;
      eb.extend(a.vertices[i]), eb.extend(a.vertices[j]);
      if (!eb.overlaps(region)) continue;
      const auto [x0, x1] = cellRange(eb, 0);
      const auto [y0, y1] = cellRange(eb, 1);
      const auto [z0, z1] = cellRange(eb, 2);
      for (int z = z0; z <= z1; ++z)
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x)
            for (std::uint32_t f : grid[(z * kRes + y) * kRes + x]) {
              const Tri& ft = b.triangles[f];
              if (eb.overlaps(faceBox[f]) &&
                  edgeCrossesFace(a.vertices[i], a.vertices[j], b.vertices[ft[0]], b.vertices[ft[1]], b.vertices[ft[2]], tol))
                return true;
            }
    }
  return false;
}

}  // namespace

std::string closedOrientedProblem(const Mesh& m) {
  if (m.triangles.empty()) return "no triangles";
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  const double scale = std::max(m.bbox().diagonal(), 1e-12);
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const Tri& t = m.triangles[f];
    const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    if (n.norm() <= 1e-14 * scale * scale) return "triangle " + std::to_string(f) + " is degenerate";
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1)
      return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " used " + std::to_string(count) +
             " times in the same direction";
    auto rev = directed.find({edge.second, edge.first});
    if (rev == directed.end())
      return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " has no opposite (open)";
  }
  double vol = 0;
  for (const Tri& t : m.triangles) vol += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  if (!(vol > 0)) return "signed volume is not positive (inward-facing)";
  return {};
}

double windingNumber(const Mesh& m, const Vec3& p) {
  double total = 0;
  for (const Tri& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]] - p, b = m.vertices[t[1]] - p, c = m.vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(num, den);
  }
  return total / (4.0 * kPi);
}

bool solidsOverlap(const Mesh& a, const Mesh& b, double tol, int samples) {
  const Aabb region = intersect(a.bbox(), b.bbox());
  if (region.empty() || ((region.hi - region.lo).array() <= tol).any()) return false;
  if (edgesCrossFaces(a, b, grown(region, tol), tol) || edgesCrossFaces(b, a, grown(region, tol), tol)) return true;
  // No crossing edges: the solids are disjoint, touching, or one lies inside the other.
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int s = 0; s < samples; ++s) {
    const Vec3 p = region.lo + (region.hi - region.lo).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    if (windingNumber(a, p) > 0.5 && windingNumber(b, p) > 0.5) return true;
  }
  return false;
}

std::string firstOverlap(const Assembly& as, double tol, int samples) {
  std::vector<Mesh> world;
  for (const Part& p : as.parts) world.push_back(as.worldMesh(p.index));
  for (std::size_t i = 0; i < world.size(); ++i)
    for (std::size_t j = i + 1; j < world.size(); ++j) {
      if (!as.partBox(static_cast<int>(i)).overlaps(as.partBox(static_cast<int>(j)))) continue;
      if (solidsOverlap(world[i], world[j], tol, samples))
        return std::to_string(i) + ":" + as.parts[i].name + " " + std::to_string(j) + ":" + as.parts[j].name;
    }
  return {};
}

std::string firstBlocker(const Assembly& as, int part, const Vec3& d, double step, double far,
                         const std::vector<int>& gone, const Vec3& start) {
  return firstBlockerOfSet(as, {part}, d, step, far, gone, start);
}

std::string firstBlockerOfSet(const Assembly& as, const std::vector<int>& moving, const Vec3& d, double step, double far,
                              const std::vector<int>& gone, const Vec3& start) {
  std::vector<Mesh> bodies;
  for (int p : moving) bodies.push_back(as.worldMesh(p));
  const double tol = 1e-6 * as.diameter;
  const Vec3 dir = d.normalized();
  auto skip = [&](int i) {
    return std::find(moving.begin(), moving.end(), i) != moving.end() || std::find(gone.begin(), gone.end(), i) != gone.end();
  };
  for (double s = step; s <= far + 1e-12; s += step) {
    // Each moving part separately: the union of several closed meshes is not one solid.
    for (const Mesh& body : bodies) {
      const Mesh m = body.translated(start + dir * s);
      const Aabb mb = m.bbox();
      for (const Part& other : as.parts) {
        if (skip(other.index) || !as.partBox(other.index).overlaps(mb)) continue;
        if (solidsOverlap(m, as.worldMesh(other.index), tol, 16)) return other.name;
      }
    }
  }
  return {};
}

std::string blockerOf(const Assembly& as, const std::string& part, const Vec3& d, const std::vector<std::string>& gone,
                      const Vec3& start, double step) {
  auto id = [&](const std::string& n) {
    auto i = as.findPart(n);
    if (!i) throw std::invalid_argument("no part named " + n);
    return *i;
  };
  std::vector<int> g;
  for (const auto& n : gone) g.push_back(id(n));
  return firstBlocker(as, id(part), d, step, as.diameter, g, start);
}

}  // namespace dismantle::testing
