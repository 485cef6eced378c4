#pragma once
// Open Inventor (.iv, ASCII and binary) and VRML (.wrl, 1.0 and 2.0) reader through Coin3D.
// Coin only parses and traverses here; it never renders (that needs a display).
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/io/load.h"

namespace dismantle {

// Every shape Coin can triangulate (Cube, Cylinder, Sphere, Cone, QuadMesh, FaceSet,
// IndexedFaceSet, TriangleStripSet, VRML 2 geometry, ...) is turned into triangles with the
// hierarchy's transforms. Which node level is a part: LoadOptions::PartLevel, see README.md.
// A part's name is its node's DEF name, or the text of a Label node that is the node's first
// child (our .iv writer uses that for names Inventor cannot spell).
std::vector<RawPart> readInventorParts(const std::string& path, const LoadOptions& options,
                                       std::vector<std::string>* warnings = nullptr);

}  // namespace dismantle
