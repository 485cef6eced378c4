#pragma once
// Local topology of one shrunk group representative, as Li & McMains' culling rules need it
// (§4.1.5.1): vertex neighbourhoods (rule 1), edges with their two faces (rule 2) and convexity
// of edges (rule 3). Computed once per group; independent of the parts it is tested against.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/geometry/mesh.h"
#include "engine/preprocess/cspace/gauss_map.h"

namespace dismantle::cspace {

struct TopoEdge {
  std::uint32_t v0 = 0, v1 = 0;  // v0 < v1
  // Third vertices of the two incident faces (only meaningful when the edge is manifold).
  std::uint32_t w0 = 0, w1 = 0;
  // Strictly reflex dihedral (exact predicate): no supporting plane, never on the boundary of C
  // (rule 3). Flat edges are kept: culling them loses boundary in touching configurations (the
  // culling test found it).
  bool reflex = false;
};

struct MeshTopology {
  std::vector<double> xyz;  // 3 per vertex (flat copy of the mesh, for DISMANTLE_HD code)
  std::vector<Tri> triangles;
  std::vector<TopoEdge> edges;
  // Neighbours of vertex v: nbr[nbrStart[v] .. nbrStart[v+1]).
  std::vector<std::uint32_t> nbrStart, nbr;
  // +1 when faces are oriented outwards (positive signed volume), −1 when inwards.
  int orientation = 1;
  // Closed, consistently oriented 2-manifold with a clear volume sign that does not intersect
  // itself: only then are the solid culling rules applied and does "overlap" have SPEC §3.6's
  // inside meaning (otherwise the weaker surface rules of culling_impl.h: surfaces block only
  // by crossing).
  bool cullable = false;
  // Why not (for the log): "open or non-manifold", "no clear volume", "intersects itself".
  std::string surfaceReason;

  // Unit outward face normals (every mesh; zero for a face too small or thin to have one that
  // rounding cannot turn by kCapMargin).
  std::vector<double> faceNormal;  // 3 per triangle
  // Gauss-map prefilter data (only when cullable): vertices that are locally convex (every incident face plane supports
  // the vertex star, exact test) are bucketed by the cap of their normal cone, the others are
  // always candidates; strictly convex-or-flat edges are bucketed by the cap of their normal arc.
  std::vector<bool> convexVertex;
  // Per vertex, the cap a face's −n must lie in for the solid rule 1 to keep it (convex vertices:
  // their normal cone's; the others: their unoriented surface cap), as one dot product.
  std::vector<CapReach> vertexReach;
  std::vector<Cap> edgeCap;
  std::vector<CapReach> edgeReach;  // edgeCap's, for capsApart
  GaussBuckets vertexBuckets, edgeBuckets;
  // The other vertices, by the unoriented cap of their cone (surface_gauss.h; saddles: always).
  GaussBuckets nonConvexVertexBuckets;
  // The same prefilter for the surface rules (every mesh; see surface_gauss.h): unoriented caps
  // of each vertex's rule-1 cone and each edge's rule-2 wedge.
  std::vector<Cap> surfaceEdgeCap;
  std::vector<CapReach> surfaceVertexReach;  // the surface rule 1's (unoriented) caps
  std::vector<CapReach> surfaceEdgeReach;    // surfaceEdgeCap's
  GaussBuckets surfaceVertexBuckets, surfaceEdgeBuckets;

  const double* vertex(std::uint32_t v) const { return &xyz[3 * static_cast<std::size_t>(v)]; }
  std::size_t vertexCount() const { return xyz.size() / 3; }
  // The box of all vertices (lo[3], hi[3]; inverted when there are none).
  void bounds(double* lo, double* hi) const;
  // Boxes (lo[3], hi[3]) of every vertex (a point) and every edge, for GaussBuckets::build.
  std::vector<double> vertexBoxes() const;
  std::vector<double> edgeBoxes() const;
};

// Welds bit-identical vertices first (see the .cpp), so vertex indices are those of the welded mesh.
MeshTopology buildTopology(const Mesh& mesh);

}  // namespace dismantle::cspace
