#pragma once
// An indexed triangle mesh. Part meshes are closed solids in the common case, but loaders keep
// open and non-manifold meshes too (they are reported, never crashed on: SPEC §3.2, §8).
#include <string>
#include <vector>

#include "engine/geometry/types.h"

namespace dismantle {

struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<Tri> triangles;

  std::size_t triangleCount() const { return triangles.size(); }
  Aabb bbox() const;
  // The mesh moved by R (rotation/scale) then t.
  Mesh transformed(const Mat3& R, const Vec3& t) const;
  Mesh translated(const Vec3& t) const;
  // Appends other's triangles (indices shifted).
  void append(const Mesh& other);
  // Every index in range and every coordinate finite; otherwise returns a description.
  std::string validate() const;
};

}  // namespace dismantle
