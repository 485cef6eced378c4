#pragma once
// Wavefront OBJ reader (our own, double precision, strict about what it cannot understand).
// Why not tinyobjloader: it silently reads malformed numbers as 0 and reports no line numbers;
// our writer prints %.17g and a round trip must be exact. tinyobjloader stays as the test oracle.
#include <string>
#include <string_view>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/io/load.h"

namespace dismantle {

// Parts of an OBJ file: each `o` statement starts a part; in a file without any `o`, each `g`
// does (a `g` inside an `o` is a material/smoothing sub-group, not a part). Faces before the first
// part statement form a part named after the file. Vertices are world coordinates (R = I).
// Polygons are fan-triangulated; negative (relative) indices are resolved; v/vt/vn forms accepted.
// Throws InputError("<file>: line N: <problem>") on malformed input, and before allocating when
// the file holds more faces or parts than the options allow.
std::vector<RawPart> readObjParts(const std::string& path, const LoadOptions& options,
                                  std::vector<std::string>* warnings = nullptr);

// The same from text already in memory; `file` names it in messages and gives the default name.
std::vector<RawPart> parseObj(std::string_view text, const std::string& file, const LoadOptions& options,
                              std::vector<std::string>* warnings = nullptr);

}  // namespace dismantle
