#pragma once
// Saving an assembly by extension (.iv, .obj, .gltf, .glb), atomically (store::writeFileAtomically:
// written next to the target, flushed to disk, renamed over it), so a good file is never replaced
// by a half-written one, even by kill -9 or a power loss (SPEC §8).
#include <string>

#include "engine/assembly/assembly.h"

namespace dismantle {

void saveAssembly(const Assembly& as, const std::string& path);

}  // namespace dismantle
