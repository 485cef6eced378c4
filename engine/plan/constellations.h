#pragma once
// Repeated constellations (issue 12; "recognise repeated subassemblies", e.g. 40 bolt-washer-nut
// stacks): the copies of a set of parts are the other sets with the same part groups in the same
// relative placement. Members of a part group differ by translation only (§3.3.3), so a copy is
// the template shifted by one vector: every template part has a part of its group at its offset
// plus that shift (within 1e-6 of the assembly diagonal). Copies never overlap the template or
// each other (the first found in part order wins). Rotated copies are different part groups
// and are not recognised.
#include <vector>

#include "engine/assembly/assembly.h"

namespace dismantle {

// The copies of `parts` (each in the template's order), the template itself excluded.
std::vector<std::vector<int>> constellationCopies(const Assembly& as, const std::vector<int>& parts);

}  // namespace dismantle
