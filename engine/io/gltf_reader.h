#pragma once
// glTF 2.0 reader (.gltf JSON with external or embedded buffers, and binary .glb) via tinygltf.
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/io/load.h"

namespace dismantle {

// Default (PartLevel::Auto): each mesh-node instance of the default scene is a part; node
// transforms (matrix or TRS) are composed down the hierarchy; all triangle primitives of the mesh
// are merged into the part; the part keeps the mesh in its own frame and R, t from the node, so
// instances of one mesh with equal rotation form one part group. Every accessor is bounds-checked
// before it is read; counts above the options' limits are refused before allocating.
std::vector<RawPart> readGltfParts(const std::string& path, const LoadOptions& options,
                                   std::vector<std::string>* warnings = nullptr);

}  // namespace dismantle
