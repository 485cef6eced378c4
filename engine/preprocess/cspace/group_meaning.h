#pragma once
// Which meaning of blocking each part group got (SPEC §3.6): a solid (its shrunk representative
// bounds a volume: overlap blocks, the solid culling rules apply) or a surface (open,
// non-manifold or self-intersecting: it blocks only by crossing). Said in the log by both
// blocking orchestrations, so a user knows why a surface model's relations read as they do.
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/core/task.h"
#include "engine/preprocess/cspace/mesh_topology.h"

namespace dismantle::cspace {

// One warning per surface group (with its reason) and a summary line when there is any.
void logGroupMeanings(const Assembly& as, const std::vector<MeshTopology>& topology, TaskContext& ctx);

}  // namespace dismantle::cspace
