#include "engine/geometry/mesh.h"

#include <cmath>

namespace dismantle {

Aabb Mesh::bbox() const {
  Aabb b;
  for (const Vec3& v : vertices) b.extend(v);
  return b;
}

Mesh Mesh::transformed(const Mat3& R, const Vec3& t) const {
  Mesh m;
  m.triangles = triangles;
  m.vertices.reserve(vertices.size());
  for (const Vec3& v : vertices) m.vertices.push_back(R * v + t);
  return m;
}

Mesh Mesh::translated(const Vec3& t) const {
  Mesh m;
  m.triangles = triangles;
  m.vertices.reserve(vertices.size());
  for (const Vec3& v : vertices) m.vertices.push_back(v + t);
  return m;
}

void Mesh::append(const Mesh& other) {
  const auto base = static_cast<std::uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const Tri& t : other.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

std::string Mesh::validate() const {
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if (!vertices[i].allFinite()) return "vertex " + std::to_string(i) + " has a non-finite coordinate";
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (std::uint32_t k : triangles[i])
      if (k >= vertices.size())
        return "triangle " + std::to_string(i) + " refers to vertex " + std::to_string(k) + " of " +
               std::to_string(vertices.size());
  return {};
}

}  // namespace dismantle
