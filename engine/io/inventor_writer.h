#pragma once
// Writes an assembly as ASCII Open Inventor 2.1: one Separator per part holding a Label (the exact
// part name, which Inventor's DEF names could not always spell), a MatrixTransform (R, t) and the
// part's mesh; a mesh shared by several parts is written once (DEF) and referenced (USE), so
// instances stay instances. Coin stores coordinates as float: a round trip is exact to float
// precision only.
#include <ostream>

#include "engine/assembly/assembly.h"

namespace dismantle {

void writeInventor(std::ostream& out, const Assembly& as);

}  // namespace dismantle
