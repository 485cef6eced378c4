#pragma once
// The preprocessing stages (SPEC §3, thesis §3.3 and §4.1), in pipeline order. Each is a free
// function over the assembly; the pipeline (engine/preprocess/pipeline.h) runs them in order,
// reports progress, and assembles the StaticInfo. Every stage polls ctx.cancelled() at least
// every few milliseconds of work and then throws Cancelled.
#include <utility>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/core/task.h"
#include "engine/preprocess/static_info.h"

namespace dismantle {

// §3.3.4 / §4.1.3: per group, the representative shape (PartGroup::shape) shrunk by λ iterations,
// never more than σ·(shape's bbox diagonal) per vertex. σ = 0 returns the shapes unchanged.
// Open or non-manifold shapes are shrunk only as far as is safe, with a warning via ctx.
// Every group's shrinking is the same; a backend may supply the safety radii (safety_radius.h).
std::vector<Mesh> shrinkShapes(const Assembly& as, const PreprocessParams& params, TaskContext& ctx);
class SafetyRadiusKernel;
std::vector<Mesh> shrinkShapes(const Assembly& as, const PreprocessParams& params, TaskContext& ctx,
                               SafetyRadiusKernel& radii);

// §3.3.2 / §4.1.4: pairs (i < j) whose original meshes come closer than D. Ascending.
std::vector<std::pair<int, int>> computeContacts(const Assembly& as, double D, TaskContext& ctx);

// SPEC §3.4: fills info.actions[p].directions, .singular[k].dir and .dual[k].primary/secondary
// (blockers empty) for every movable part; fixed parts get no actions.
void prepareActions(const Assembly& as, const PreprocessParams& params, StaticInfo& info);

// SPEC §3.5–3.8: fills the blockers of every prepared action from the shrunk shapes
// (info.shrunkShapes) with the C-Space method, AABB prefilter and fixed-part occlusion.
void computeBlockingCpu(const Assembly& as, StaticInfo& info, TaskContext& ctx);

// SPEC §3.9 / §4.1.5.4: pairs (A, B), A < B, that no action of A frees from B and no action of B
// frees from A (pairwise, ignoring all other parts).
std::vector<std::pair<int, int>> findUnities(const StaticInfo& info);

}  // namespace dismantle
