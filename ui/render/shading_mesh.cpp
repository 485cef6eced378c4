#include "ui/render/shading_mesh.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <algorithm>
#include <array>
#include <unordered_map>

namespace dismantle::ui {
namespace {

struct PositionKey {
  double x, y, z;
  bool operator==(const PositionKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    std::size_t h = 1469598103934665603ull;
    for (double v : {k.x, k.y, k.z}) {
      std::uint64_t bits;
      std::memcpy(&bits, &v, 8);
      h = (h ^ bits) * 1099511628211ull;
    }
    return h;
  }
};

double cornerAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, v = c - a;
  const double nu = u.norm(), nv = v.norm();
  if (nu == 0 || nv == 0) return 0;
  return std::acos(std::clamp(u.dot(v) / (nu * nv), -1.0, 1.0));
}

}  // namespace

std::vector<ShadingVertex> buildShadingVertices(const Mesh& mesh) {
  const std::size_t nt = mesh.triangles.size();
  // Weld by exact position: loaders often split vertices at material or normal seams.
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> weld;
  std::vector<std::uint32_t> welded(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec3& p = mesh.vertices[v];
    welded[v] = weld.try_emplace(PositionKey{p.x(), p.y(), p.z()}, std::uint32_t(weld.size())).first->second;
  }
  std::vector<Vec3> faceNormal(nt);
  std::vector<std::array<double, 3>> angle(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const Tri& tri = mesh.triangles[t];
    const Vec3 &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
    const Vec3 n = (b - a).cross(c - a);
    faceNormal[t] = n.norm() > 0 ? n.normalized() : Vec3::Zero();
    angle[t] = {cornerAngle(a, b, c), cornerAngle(b, c, a), cornerAngle(c, a, b)};
  }
  // Incident (triangle, corner) lists per welded vertex, as CSR.
  std::vector<std::uint32_t> start(weld.size() + 1, 0);
  for (const Tri& tri : mesh.triangles)
    for (std::uint32_t v : tri) ++start[welded[v] + 1];
  for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  std::vector<std::uint32_t> incident(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) incident[fill[welded[mesh.triangles[t][k]]]++] = std::uint32_t(t * 3 + k);

  const double creaseCos = std::cos(kCreaseDeg * 3.14159265358979 / 180.0);
  std::vector<ShadingVertex> out(nt * 3);
  for (std::size_t t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh.vertices[mesh.triangles[t][k]];
      const std::uint32_t w = welded[mesh.triangles[t][k]];
      Vec3 n = Vec3::Zero();
      for (std::uint32_t i = start[w]; i < start[w + 1]; ++i) {
        const std::uint32_t other = incident[i] / 3, corner = incident[i] % 3;
        if (faceNormal[other].dot(faceNormal[t]) >= creaseCos) n += angle[other][corner] * faceNormal[other];
      }
      if (n.norm() == 0) n = faceNormal[t];
      n = n.norm() > 0 ? n.normalized() : Vec3::UnitZ();
      ShadingVertex& sv = out[t * 3 + k];
      sv.position[0] = float(p.x()), sv.position[1] = float(p.y()), sv.position[2] = float(p.z());
      sv.normal[0] = float(n.x()), sv.normal[1] = float(n.y()), sv.normal[2] = float(n.z());
    }
  }
  return out;
}

}  // namespace dismantle::ui
