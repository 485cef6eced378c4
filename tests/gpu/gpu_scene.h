#pragma once
// Random small scenes for the backend-equality tests, and an exact comparison of the blocking
// relations of two StaticInfos (every mask, primary stop and secondary range).
#include <functional>
#include <random>
#include <string>

#include "engine/assembly/assembly.h"
#include "engine/preprocess/pipeline.h"
#include "engine/preprocess/static_info.h"

namespace dismantle::gputest {

// 2..maxParts closed parts: axis-aligned boxes packed with small gaps, some touching or
// overlapping, rotated boxes and tetrahedra, repeated meshes (part groups with several members),
// part 0 fixed in some scenes.
Assembly randomAssembly(std::mt19937_64& rng, int maxParts);

// The pipeline with shrinking off (σ = 0: shrunk = group shapes), no contacts, the real
// directions stage, the given blocking stage and no unities: everything that differs between
// two runs is the blocking stage.
StaticInfo runBlockingOnly(const Assembly& as, const PreprocessParams& params,
                           const std::function<void(const Assembly&, StaticInfo&, TaskContext&)>& blocking);

// Empty when the blocking relations are identical; else the first difference, in words.
std::string firstDifference(const StaticInfo& expected, const StaticInfo& actual);

// Total number of stored relations (masks + primaries + secondary blockers): shows a test
// compared something.
std::size_t relationCount(const StaticInfo& info);

}  // namespace dismantle::gputest
