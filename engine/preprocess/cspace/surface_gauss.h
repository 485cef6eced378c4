#pragma once
// Gauss-map buckets for the surface rules (culling_impl.h), the pairs where a mesh is open or
// non-manifold. Those rules never use the orientation, so every set here is *unoriented*: a cap
// and its antipode (Cap::symmetric).
//
// Rule 2 keeps edge pair (eA, eB) only if c = eA × eB does not see B's two faces strictly on both
// sides, nor A's: ±ĉ lies in each edge's "wedge" (the arc of directions ⊥ e between its two face
// normals, oriented so each normal has the other face behind it). Both wedges lie on the great
// circle ⊥ e, so the pair can pass only where the two unoriented wedges meet.
// Rule 1 keeps face f against vertex y only if n_f ∈ K ∪ −K with K = {n : n·(y_i − y) >= 0 for all
// neighbours y_i}; where y's star is one closed, consistently oriented fan whose every face plane
// supports the star, K is the cone of those face normals (a convex cone's facet normals generate
// its dual), bounded by their cap. For any star, K is also bounded from the neighbour directions
// alone (neighbourCone in the .cpp: near-flat bumpy fans, saddles, rims); the tighter one is used.
// Anything not shown to have such a set (boundary and non-manifold edges, vertices whose
// neighbours leave a half-plane gap, sliver normals) is an "always" candidate, so the buckets stay a pure prefilter: the
// exact rule decides every pair they pass (culling_test compares with the unbucketed rules).
#include "engine/preprocess/cspace/mesh_topology.h"

namespace dismantle::cspace {

// The unoriented cap of every vertex's rule-1 cone (kWholeSphere where none is shown); facesAt[v]
// lists the triangles at v.
std::vector<Cap> surfaceVertexCaps(const MeshTopology& t, const std::vector<std::vector<std::uint32_t>>& facesAt);

// Fills surfaceEdgeCap, surfaceEdgeBuckets and surfaceVertexBuckets (from surfaceVertexCaps).
void buildSurfaceGaussData(MeshTopology& t, const std::vector<Cap>& vertexCaps);

}  // namespace dismantle::cspace
