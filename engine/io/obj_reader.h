#pragma once
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/io/load.h"

namespace dismantle {

// OBJ through tinyobjloader: each `o`/`g` is a part, vertices are in world coordinates (R = I).
std::vector<RawPart> readObjParts(const std::string& path, const LoadOptions& options);

}  // namespace dismantle
