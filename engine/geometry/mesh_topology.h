#pragma once
// Connectivity of a triangle mesh: vertex stars and the edge defects that make a mesh open or
// non-manifold (SPEC §3.2: such meshes are reported and only shrunk where it is safe).
#include <cstdint>
#include <span>
#include <vector>

#include "engine/geometry/mesh.h"

namespace dismantle {

struct MeshTopology {
  // Vertex star in CSR form: faces of vertex v are starList[starBegin[v] .. starBegin[v+1]), ascending.
  std::vector<std::uint32_t> starBegin, starList;
  // 1 for vertices on a boundary, non-manifold or misoriented edge, on a repeated-index
  // triangle, or whose star is not a single fan (bow-tie).
  std::vector<std::uint8_t> irregular;
  std::size_t boundaryEdges = 0;      // used by one triangle
  std::size_t nonManifoldEdges = 0;   // used by more than two triangles
  std::size_t misorientedEdges = 0;   // two triangles traversing it the same way
  std::size_t degenerateTriangles = 0;  // a vertex index repeated
  std::size_t bowtieVertices = 0;

  std::span<const std::uint32_t> star(std::uint32_t v) const {
    return {starList.data() + starBegin[v], starList.data() + starBegin[v + 1]};
  }
  bool closedManifold() const {
    return boundaryEdges == 0 && nonManifoldEdges == 0 && misorientedEdges == 0 &&
           degenerateTriangles == 0 && bowtieVertices == 0;
  }
};

MeshTopology buildTopology(const Mesh& mesh);

// Merges vertices with bit-identical coordinates (loaders may emit triangle soup). map[i] is the
// welded index of input vertex i; the welded vertices keep first-occurrence order.
Mesh weldIdenticalVertices(const Mesh& mesh, std::vector<std::uint32_t>* map);

// Six times the signed volume; > 0 for an outward-oriented closed mesh.
double signedVolume6(const Mesh& mesh);

}  // namespace dismantle
