#pragma once
// Iterative mesh shrinking (§3.3.4, §4.1.3): the one-mesh form used by shrinkShapes (stages.h).
#include <cstddef>
#include <string>

#include "engine/core/task.h"
#include "engine/geometry/mesh.h"

namespace dismantle {

class SafetyRadiusKernel;

struct ShrinkReport {
  int iterationsWithMoves = 0;
  std::size_t fixedVertices = 0;     // never moved: on open / non-manifold edges, bow-ties
  std::size_t revertedMoves = 0;     // tentative moves undone by the fold or inside checks
  double maxDisplacement = 0;        // largest |shrunk − original| over the vertices
  bool closedManifold = true;
  std::string problem;               // non-empty for open, non-manifold or misoriented meshes
};

// Shrinks mesh by `iterations` rounds (λ); each round every regular vertex moves along its
// angle-weighted inward normal by half its safety radius (distance from its incident faces to all
// faces that share no vertex with them, at the start of the round) less 1e-9 of the diagonal
// (so facing surfaces never touch exactly), with at most maxDistance of
// total travel (σ·diagonal). A tentative move is undone for the round when it would fold a vertex
// star (flip a face, or make two faces that share one vertex meet elsewhere) or leave the
// original solid; faces sharing no vertex cannot meet because each moves < half their distance.
// Vertices with bit-identical coordinates are treated as one. Misoriented meshes are returned
// unchanged; open or non-manifold ones keep their irregular vertices fixed (and, having no
// solid, skip the inside check). Deterministic for any thread count. Polls ctx.cancelled()
// once per block of vertices or faces and throws Cancelled; reports progress as
// progressBase + progressSpan · (round / iterations).
// radii: the backend's safety-radius kernel (safety_radius.h); null for the CPU's.
Mesh shrinkMesh(const Mesh& mesh, double maxDistance, int iterations, TaskContext& ctx,
                ShrinkReport* report = nullptr, double progressBase = 0.0, double progressSpan = 1.0,
                SafetyRadiusKernel* radii = nullptr);

}  // namespace dismantle
