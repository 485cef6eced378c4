#pragma once
// Saving an assembly by extension (.iv, .obj, .gltf, .glb), atomically: the file is written next
// to the target and renamed over it only when complete, so a good file is never replaced by a
// half-written one (SPEC §8).
#include <string>

#include "engine/assembly/assembly.h"

namespace dismantle {

void saveAssembly(const Assembly& as, const std::string& path);

}  // namespace dismantle
