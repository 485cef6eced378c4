#include "scene_util.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>

namespace dismantle::test {

Mesh boxMesh(const Vec3& lo, const Vec3& hi) {
  Mesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.push_back(Vec3(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z()));
  // outward, counter-clockwise seen from outside
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    m.triangles.push_back({static_cast<std::uint32_t>(f[0]), static_cast<std::uint32_t>(f[1]),
                           static_cast<std::uint32_t>(f[2])});
    m.triangles.push_back({static_cast<std::uint32_t>(f[0]), static_cast<std::uint32_t>(f[2]),
                           static_cast<std::uint32_t>(f[3])});
  }
  return m;
}

Mesh tetraMesh(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  Mesh m;
  m.vertices = {a, b, c, d};
  const bool positive = (b - a).cross(c - a).dot(d - a) > 0;
  // with positive orientation, (a,c,b) faces away from d
  if (positive)
    m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  else
    m.triangles = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}};
  return m;
}

namespace {
// Extrudes a simple polygon (counter-clockwise in x–y or x–z) given with a triangulation of its
// cap; axis 2 = extrude along z (profile in x–y), axis 1 = along y (profile in x–z).
Mesh extrude(const std::vector<std::array<double, 2>>& poly, const std::vector<std::array<int, 3>>& cap, double e0,
             double e1, int axis) {
  Mesh m;
  const int n = static_cast<int>(poly.size());
  auto place = [&](double a, double b, double e) { return axis == 2 ? Vec3(a, b, e) : Vec3(a, e, b); };
  for (const auto& p : poly) m.vertices.push_back(place(p[0], p[1], e0));
  for (const auto& p : poly) m.vertices.push_back(place(p[0], p[1], e1));
  auto tri = [&](int a, int b, int c) {
    m.triangles.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(c)});
  };
  // for axis 1 the map (a, b, e) -> (a, e, b) is a reflection: flip every face
  const bool flip = axis == 1;
  for (const auto& f : cap) {
    if (!flip) {
      tri(n + f[0], n + f[1], n + f[2]);
      tri(f[0], f[2], f[1]);
    } else {
      tri(n + f[0], n + f[2], n + f[1]);
      tri(f[0], f[1], f[2]);
    }
  }
  for (int k = 0; k < n; ++k) {
    const int j = (k + 1) % n;
    if (!flip) {
      tri(k, j, n + j);
      tri(k, n + j, n + k);
    } else {
      tri(k, n + j, j);
      tri(k, n + k, n + j);
    }
  }
  return m;
}
}  // namespace

Mesh squareFrameMesh(double outer, double inner, double z0, double z1) {
  Mesh m;
  const double O = outer, I = inner;
  const double ox[4] = {-O, O, O, -O}, oy[4] = {-O, -O, O, O}, ix[4] = {-I, I, I, -I}, iy[4] = {-I, -I, I, I};
  // vertices: outer bottom 0-3, inner bottom 4-7, outer top 8-11, inner top 12-15
  for (double z : {z0, z1}) {
    for (int k = 0; k < 4; ++k) m.vertices.push_back(Vec3(ox[k], oy[k], z));
    for (int k = 0; k < 4; ++k) m.vertices.push_back(Vec3(ix[k], iy[k], z));
  }
  auto tri = [&](int a, int b, int c) {
    m.triangles.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(c)});
  };
  for (int k = 0; k < 4; ++k) {
    const int j = (k + 1) % 4;
    // top annulus (normal +z): outer k, outer j, inner j, inner k
    tri(8 + k, 8 + j, 12 + j);
    tri(8 + k, 12 + j, 12 + k);
    // bottom annulus (normal −z)
    tri(k, 4 + j, j);
    tri(k, 4 + k, 4 + j);
    // outer wall (normal outwards)
    tri(k, j, 8 + j);
    tri(k, 8 + j, 8 + k);
    // inner wall (normal towards the hole's axis)
    tri(4 + k, 12 + j, 4 + j);
    tri(4 + k, 12 + k, 12 + j);
  }
  return m;
}

Mesh hollowBoxMesh(const Vec3& lo, const Vec3& hi, const Vec3& innerLo, const Vec3& innerHi) {
  Mesh m = boxMesh(lo, hi);
  Mesh in = boxMesh(innerLo, innerHi);
  for (Tri& t : in.triangles) std::swap(t[1], t[2]);
  m.append(in);
  return m;
}

Mesh tPrismMesh(double w, double z0, double z1, double headHalf, double headH) {
  const double H = headHalf, zt = z1 + headH;
  // counter-clockwise in (x, z)
  const std::vector<std::array<double, 2>> poly = {{-w, z0}, {w, z0}, {w, z1}, {H, z1}, {H, zt}, {-H, zt}, {-H, z1}, {-w, z1}};
  const std::vector<std::array<int, 3>> cap = {{0, 1, 2}, {0, 2, 7}, {7, 2, 4}, {2, 3, 4}, {7, 4, 5}, {7, 5, 6}};
  return extrude(poly, cap, -w, w, 1);
}

Mesh lPrismMesh(double s, double h) {
  const double px[6] = {0, 2, 2, 1, 1, 0}, py[6] = {0, 0, 1, 1, 2, 2};
  Mesh m;
  for (int k = 0; k < 6; ++k) m.vertices.push_back(Vec3(s * px[k], s * py[k], 0));
  for (int k = 0; k < 6; ++k) m.vertices.push_back(Vec3(s * px[k], s * py[k], h));
  // cap fan from the reflex corner 3 (the L is star-shaped from it); top CCW, bottom reversed
  const int fan[4][3] = {{3, 4, 5}, {3, 5, 0}, {3, 0, 1}, {3, 1, 2}};
  for (const auto& f : fan) {
    m.triangles.push_back({static_cast<std::uint32_t>(6 + f[0]), static_cast<std::uint32_t>(6 + f[1]),
                           static_cast<std::uint32_t>(6 + f[2])});
    m.triangles.push_back({static_cast<std::uint32_t>(f[0]), static_cast<std::uint32_t>(f[2]),
                           static_cast<std::uint32_t>(f[1])});
  }
  for (std::uint32_t k = 0; k < 6; ++k) {
    const std::uint32_t j = (k + 1) % 6;
    m.triangles.push_back({k, j, 6 + j});
    m.triangles.push_back({k, 6 + j, 6 + k});
  }
  return m;
}

PreparedScene prepareScene(const SceneSpec& spec, int res, double fovDeg, int stops, const std::vector<Vec3>& extra,
                           const std::vector<Vec3>& perpendicular) {
  PreparedScene ps;
  ps.as = buildAssembly(spec.parts, "memory", "memory");
  StaticInfo& info = ps.info;
  info.params.res = res;
  info.params.fovDeg = fovDeg;
  info.params.stops = stops;
  info.diameter = ps.as.diameter;
  info.delta = ps.as.diameter / stops;
  const std::size_t np = ps.as.parts.size();
  info.fixed.assign(np, false);
  info.separator.assign(np, false);
  for (std::size_t p = 0; p < np && p < spec.fixed.size(); ++p) info.fixed[p] = spec.fixed[p];
  for (const PartGroup& g : ps.as.groups) info.shrunkShapes.push_back(g.shape);
  info.actions.resize(np);
  const std::vector<Vec3> axes = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()};
  for (std::size_t p = 0; p < np; ++p) {
    if (info.fixed[p]) continue;
    PartActions& a = info.actions[p];
    a.directions = axes;
    for (const Vec3& e : extra) a.directions.push_back(e);
    for (const Vec3& d : a.directions) a.singular.push_back({d, {}});
    for (const Vec3& pr : axes)
      for (const Vec3& se : axes)
        if (pr.dot(se) == 0) a.dual.push_back({pr, se, {}, {}});
    for (std::size_t k = 0; k < extra.size() && k < perpendicular.size(); ++k) {
      a.dual.push_back({extra[k], perpendicular[k], {}, {}});
      a.dual.push_back({perpendicular[k], extra[k], {}, {}});
    }
  }
  return ps;
}

namespace {

struct Blob {  // axis-aligned boxes whose union is the part (for gap checks)
  std::vector<Aabb> boxes;
};

double gapBetween(const Aabb& a, const Aabb& b) {
  double g = -1e300;
  for (int c = 0; c < 3; ++c) g = std::max({g, b.lo[c] - a.hi[c], a.lo[c] - b.hi[c]});
  return g;  // > 0: separated along some axis by at least g
}

SceneSpec axisAlignedScene(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> U(0, 1);
  SceneSpec s;
  std::vector<Blob> blobs;
  // a small palette so that some parts share a mesh (part groups)
  std::vector<Vec3> palette;
  for (int k = 0; k < 3; ++k) palette.push_back(Vec3(0.3 + 1.2 * U(rng), 0.3 + 1.2 * U(rng), 0.3 + 1.2 * U(rng)));
  for (int attempt = 0; attempt < 400 && static_cast<int>(s.parts.size()) < count; ++attempt) {
    const bool isL = U(rng) < 0.3;
    const double ls = 0.3 + 0.4 * U(rng), lh = 0.3 + 0.9 * U(rng);
    const Vec3 size = palette[static_cast<std::size_t>(U(rng) * 3) % 3];
    Blob blob;
    Mesh mesh;
    if (isL) {
      mesh = lPrismMesh(ls, lh);
      blob.boxes = {Aabb{Vec3(0, 0, 0), Vec3(2 * ls, ls, lh)}, Aabb{Vec3(0, 0, 0), Vec3(ls, 2 * ls, lh)}};
    } else {
      mesh = boxMesh(Vec3::Zero(), size);
      blob.boxes = {Aabb{Vec3::Zero(), size}};
    }
    Vec3 t;
    if (blobs.empty()) {
      t = Vec3::Zero();
    } else {
      // next to a random existing component box, across a random small gap
      const Blob& other = blobs[static_cast<std::size_t>(U(rng) * blobs.size()) % blobs.size()];
      const Aabb& ob = other.boxes[static_cast<std::size_t>(U(rng) * other.boxes.size()) % other.boxes.size()];
      const Aabb& mine = blob.boxes[0];
      const int axis = static_cast<int>(U(rng) * 3) % 3;
      const bool plus = U(rng) < 0.5;
      const double gap = 0.02 + 0.18 * U(rng);
      for (int c = 0; c < 3; ++c)
        t[c] = ob.lo[c] + (ob.hi[c] - ob.lo[c]) * U(rng) - (mine.hi[c] - mine.lo[c]) * U(rng);
      t[axis] = plus ? ob.hi[axis] + gap - mine.lo[axis] : ob.lo[axis] - gap - mine.hi[axis];
    }
    Blob placed;
    for (const Aabb& b : blob.boxes) placed.boxes.push_back(b.translated(t));
    bool ok = true;
    for (const Blob& o : blobs)
      for (const Aabb& x : o.boxes)
        for (const Aabb& y : placed.boxes) ok = ok && gapBetween(x, y) >= 0.02;
    if (!ok) continue;
    blobs.push_back(placed);
    RawPart rp;
    rp.name = "p" + std::to_string(s.parts.size());
    rp.mesh = mesh;
    rp.t = t;
    s.parts.push_back(rp);
  }
  return s;
}

Mat3 randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> N(0, 1);
  Eigen::Quaterniond q(N(rng), N(rng), N(rng), N(rng));
  q.normalize();
  return q.toRotationMatrix();
}

SceneSpec rotatedScene(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> U(0, 1);
  std::normal_distribution<double> N(0, 1);
  SceneSpec s;
  std::vector<std::pair<Vec3, double>> spheres;
  for (int attempt = 0; attempt < 400 && static_cast<int>(s.parts.size()) < count; ++attempt) {
    Mesh mesh;
    const double kind = U(rng);
    if (kind < 0.4) {
      const Vec3 h(0.2 + 0.8 * U(rng), 0.2 + 0.8 * U(rng), 0.2 + 0.8 * U(rng));
      mesh = boxMesh(-h, h);
    } else if (kind < 0.75) {
      mesh = tetraMesh(Vec3(N(rng), N(rng), N(rng)) * 0.6, Vec3(N(rng), N(rng), N(rng)) * 0.6,
                       Vec3(N(rng), N(rng), N(rng)) * 0.6, Vec3(N(rng), N(rng), N(rng)) * 0.6);
      const Vec3* v = mesh.vertices.data();
      if (std::abs((v[1] - v[0]).cross(v[2] - v[0]).dot(v[3] - v[0])) < 0.05) continue;  // sliver
    } else {
      mesh = lPrismMesh(0.3 + 0.4 * U(rng), 0.3 + 0.6 * U(rng));
    }
    Vec3 c = Vec3::Zero();
    for (const Vec3& v : mesh.vertices) c += v;
    c /= static_cast<double>(mesh.vertices.size());
    double r = 0;
    for (const Vec3& v : mesh.vertices) r = std::max(r, (v - c).norm());
    const Mat3 R = randomRotation(rng);
    Vec3 centre = Vec3::Zero();
    if (!spheres.empty()) {
      const auto& [oc, orad] = spheres[static_cast<std::size_t>(U(rng) * spheres.size()) % spheres.size()];
      Vec3 dir(N(rng), N(rng), N(rng));
      dir.normalize();
      centre = oc + dir * (orad + r + 0.02 + 0.2 * U(rng));
    }
    bool ok = true;
    for (const auto& [oc, orad] : spheres) ok = ok && (oc - centre).norm() >= orad + r + 0.02;
    if (!ok) continue;
    spheres.push_back({centre, r});
    RawPart rp;
    rp.name = "r" + std::to_string(s.parts.size());
    rp.mesh = mesh;
    rp.R = R;
    rp.t = centre - R * c;
    s.parts.push_back(rp);
  }
  return s;
}

}  // namespace

SceneSpec randomScene(std::mt19937_64& rng, int maxParts) {
  std::uniform_real_distribution<double> U(0, 1);
  const int count = 2 + static_cast<int>(U(rng) * (maxParts - 1));
  SceneSpec s = U(rng) < 0.55 ? axisAlignedScene(rng, count) : rotatedScene(rng, count);
  s.fixed.assign(s.parts.size(), false);
  if (s.parts.size() > 2 && U(rng) < 0.4) s.fixed[0] = true;
  return s;
}


}  // namespace dismantle::test
