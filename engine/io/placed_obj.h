#pragma once
// Assemblies given as one OBJ file per part plus a JSON file of poses (the ASAP benchmark layout,
// tests/data/obj_asap_beam_assembly): {"NAME": {"final_state": [x, y, z, rx, ry, rz], ...}, ...}
// places NAME.obj (next to the JSON) by R = Rz(rz)·Ry(ry)·Rx(rx) (extrinsic x, then y, then z;
// radians) and t = (x, y, z). "final_state" is the assembled pose; a part given only a "pose"
// array uses that instead.
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/io/load.h"

namespace dismantle {

std::vector<RawPart> readPlacedObjParts(const std::string& jsonPath, const LoadOptions& options,
                                        std::vector<std::string>* warnings = nullptr);

// R = Rz(rz)·Ry(ry)·Rx(rx).
Mat3 eulerXyzExtrinsic(double rx, double ry, double rz);

}  // namespace dismantle
