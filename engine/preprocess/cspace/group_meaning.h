#pragma once
// Which meaning of blocking each part group got (SPEC §3.6): a solid (its shrunk representative
// bounds a volume: overlap blocks, the solid culling rules apply) or a surface (open,
// non-manifold or self-intersecting: it blocks only by crossing). Said in the log by both
// blocking orchestrations, so a user knows why a surface model's relations read as they do.
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/core/task.h"
#include "engine/preprocess/static_info.h"
#include "engine/preprocess/cspace/mesh_topology.h"

namespace dismantle::cspace {

// One warning per surface group (with its reason) and a summary line when there is any.
void logGroupMeanings(const Assembly& as, const std::vector<MeshTopology>& topology, TaskContext& ctx);

// The topology of every group's shrunk representative (rules 1–3 and the meaning need it once
// per group), built in parallel and polling ctx between groups (the self-intersection check of a
// large shrunk mesh takes seconds: a close must not wait for all of them), then logged as above.
// Throws Cancelled.
std::vector<MeshTopology> groupTopologies(const Assembly& as, const StaticInfo& info, TaskContext& ctx);

}  // namespace dismantle::cspace
