#pragma once
// The culling kernels of the device's C-space build (cuda_cspace_build.h): every Kaul–Rossignac
// candidate of a batch tested with the host's rules in their filtered form, kept ones appended.
#include "gpu/device_build_data.h"

namespace dismantle::gpu {

// The prefix sums of the regions of jobs[regionJobs[0, count)] from their bits.
void launchRegionSums(const DevBuildJob* jobs, const int* regionJobs, unsigned count);
// face(X) ⊕ vertex(−Y) for the face–vertex segments, edge(B) ⊕ edge(−A) for the edge ones.
void launchFaceVertex(const Segment* segs, int count, unsigned blocks, const DevTopo* topo, const DevBuildJob* jobs,
                      const Output& out);
// bucketed: each A edge scans the Gauss-map lists of B's edges its arc can meet (one warp per A
// edge) instead of every B edge; the same primitives.
void launchEdgeEdge(const Segment* segs, int count, unsigned blocks, const DevTopo* topo, const DevBuildJob* jobs,
                    const Output& out, bool bucketed);

}  // namespace dismantle::gpu
