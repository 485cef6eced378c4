#pragma once
// Writes an assembly as OBJ in world placement, one `o NAME` per part (SPEC §6 `export`).
#include <ostream>
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"

namespace dismantle {

// shapes: per group, the mesh to write (PartGroup::shape for --original, shrunk for --shrunk).
void writeObj(std::ostream& out, const Assembly& as, const std::vector<Mesh>& shapes);
void writeObj(std::ostream& out, const Assembly& as);

}  // namespace dismantle
