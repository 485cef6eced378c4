#pragma once
// Closed, outward-oriented test meshes shared by the geometry, shrink and contacts tests and the
// shrink benchmark: boxes, ring prisms (hexagonal nut with a hole, tubes), icospheres and random
// star-shaped blobs (embedded by construction: the radial image of a convex triangulation).
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <utility>

#include "engine/geometry/mesh.h"

namespace dismantle::test {

// Quad q (counter-clockwise in the face's (u, v) frame, (u, v, axis) right-handed) as two
// triangles facing +axis (side 1) or −axis (side 0).
inline void appendBoxQuad(Mesh& m, const std::uint32_t q[4], int side) {
  if (side == 1) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  } else {
    m.triangles.push_back({q[0], q[2], q[1]});
    m.triangles.push_back({q[0], q[3], q[2]});
  }
}

inline Mesh boxMesh(const Vec3& lo, const Vec3& hi, int n = 1) {
  // Each face an n×n grid of quads, two triangles each; shared vertices are welded by index.
  Mesh m;
  std::map<std::tuple<int, int, int>, std::uint32_t> index;
  const auto vertex = [&](int i, int j, int k) {
    const auto key = std::make_tuple(i, j, k);
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    const Vec3 t(double(i) / n, double(j) / n, double(k) / n);
    m.vertices.push_back(lo + (hi - lo).cwiseProduct(t));
    return index[key] = static_cast<std::uint32_t>(m.vertices.size() - 1);
  };
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
          std::uint32_t q[4];
          const int corners[4][2] = {{a, b}, {a + 1, b}, {a + 1, b + 1}, {a, b + 1}};
          for (int c = 0; c < 4; ++c) {
            int ijk[3];
            ijk[axis] = side * n;
            ijk[u] = corners[c][0];
            ijk[v] = corners[c][1];
            q[c] = vertex(ijk[0], ijk[1], ijk[2]);
          }
          appendBoxQuad(m, q, side);
        }
      }
    }
  }
  return m;
}

// A prism over the region between an outer regular outerCount-gon (circumradius outerR, a vertex
// at angle 0) and an inner regular innerCount-gon (circumradius innerR, vertices at half-step
// angles), z in [-h/2, h/2]. outerCount = 6 gives a hexagonal nut, equal counts a tube.
inline Mesh ringPrism(int outerCount, double outerR, int innerCount, double innerR, double h) {
  Mesh m;
  const double tau = 2 * std::numbers::pi;
  const auto outerAngle = [&](int i) { return tau * i / outerCount; };
  const auto innerAngle = [&](int j) { return tau * (j + 0.5) / innerCount; };
  // Vertex layout: outer bottom, outer top, inner bottom, inner top.
  const auto ob = [&](int i) { return static_cast<std::uint32_t>(i % outerCount); };
  const auto ot = [&](int i) { return static_cast<std::uint32_t>(outerCount + i % outerCount); };
  const auto ib = [&](int j) { return static_cast<std::uint32_t>(2 * outerCount + j % innerCount); };
  const auto it = [&](int j) { return static_cast<std::uint32_t>(2 * outerCount + innerCount + j % innerCount); };
  for (double z : {-h / 2, h / 2})
    for (int i = 0; i < outerCount; ++i)
      m.vertices.emplace_back(outerR * std::cos(outerAngle(i)), outerR * std::sin(outerAngle(i)), z);
  for (double z : {-h / 2, h / 2})
    for (int j = 0; j < innerCount; ++j)
      m.vertices.emplace_back(innerR * std::cos(innerAngle(j)), innerR * std::sin(innerAngle(j)), z);
  for (int i = 0; i < outerCount; ++i) {
    m.triangles.push_back({ob(i), ob(i + 1), ot(i + 1)});
    m.triangles.push_back({ob(i), ot(i + 1), ot(i)});
  }
  for (int j = 0; j < innerCount; ++j) {  // hole wall faces the axis
    m.triangles.push_back({ib(j), it(j + 1), ib(j + 1)});
    m.triangles.push_back({ib(j), it(j), it(j + 1)});
  }
  // Annuli: zip the two loops by angle.
  int io = 0, ii = 0;
  while (io < outerCount || ii < innerCount) {
    const double a = io < outerCount ? outerAngle(io + 1) : 1e9;
    const double b = ii < innerCount ? innerAngle(ii + 1) : 1e9;
    if (a < b) {
      m.triangles.push_back({ot(io), ot(io + 1), it(ii)});
      m.triangles.push_back({ob(io), ib(ii), ob(io + 1)});
      ++io;
    } else {
      m.triangles.push_back({ot(io), it(ii + 1), it(ii)});
      m.triangles.push_back({ob(io), ib(ii), ib(ii + 1)});
      ++ii;
    }
  }
  return m;
}

inline Mesh icosphere(int subdivisions, double radius = 1.0, const Vec3& centre = Vec3::Zero()) {
  Mesh m;
  const double t = (1 + std::sqrt(5.0)) / 2;
  const double base[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& b : base) m.vertices.push_back(Vec3(b[0], b[1], b[2]).normalized());
  m.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      auto f = mid.find(key);
      if (f != mid.end()) return f->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      return mid[key] = static_cast<std::uint32_t>(m.vertices.size() - 1);
    };
    std::vector<Tri> next;
    for (const Tri& tr : m.triangles) {
      const std::uint32_t ab = midpoint(tr[0], tr[1]), bc = midpoint(tr[1], tr[2]), ca = midpoint(tr[2], tr[0]);
      next.push_back({tr[0], ab, ca});
      next.push_back({tr[1], bc, ab});
      next.push_back({tr[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    m.triangles = std::move(next);
  }
  for (Vec3& v : m.vertices) v = centre + radius * v;
  return m;
}

// A random star-shaped blob: icosphere vertices pushed to radius 1 + (bumps in [-amp, amp]).
inline Mesh randomBlob(std::mt19937& rng, int subdivisions, double amp = 0.4) {
  Mesh m = icosphere(subdivisions);
  std::uniform_real_distribution<double> u(-1, 1);
  Vec3 dirs[4];
  double phase[4];
  for (int k = 0; k < 4; ++k) {
    dirs[k] = Vec3(u(rng), u(rng), u(rng)) * 3.0;
    phase[k] = u(rng) * 3;
  }
  for (Vec3& v : m.vertices) {
    double r = 0;
    for (int k = 0; k < 4; ++k) r += std::sin(dirs[k].dot(v) + phase[k]);
    v *= 1 + amp * r / 4 + 0.1 * amp * u(rng);
  }
  return m;
}

}  // namespace dismantle::test
