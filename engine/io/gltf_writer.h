#pragma once
// Writes an assembly as glTF 2.0: one node per part (name, matrix = [R | t]) referencing one mesh
// per distinct mesh, so parts of a group share their mesh (instancing kept). Positions are float
// (the only type glTF allows); meshes are stored centred, so the loss is relative to part size,
// and translations stay double in the JSON.
#include <ostream>

#include "engine/assembly/assembly.h"

namespace dismantle {

// .gltf: one JSON file with the buffer embedded as a base64 data URI.
void writeGltf(std::ostream& out, const Assembly& as);
// .glb: the binary container (JSON chunk + BIN chunk).
void writeGlb(std::ostream& out, const Assembly& as);

}  // namespace dismantle
