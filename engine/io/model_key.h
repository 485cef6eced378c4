#pragma once
// The key static information records for its model (StaticInfo::modelHash): what made the meshes
// it was computed on. The file's bytes (store::modelContentHash), and for a tessellated format
// (STEP, IGES) the tessellation too, "fnv1a64:<16 hex>+mesh:0.001,0.5": the same file meshed
// finer is another model to preprocessing, so its cached information never serves the other.
#include <optional>
#include <string>

#include "engine/io/load.h"
#include "engine/preprocess/static_info.h"

namespace dismantle {

// The key of the model at `path` as loadAssembly(path, options) reads it; InputError when the
// file cannot be read.
std::string modelHash(const std::string& path, const LoadOptions& options);

// The file's part of a key: what does not depend on the tessellation (the view's up axis is
// remembered per file, not per meshing).
std::string contentOfKey(const std::string& key);

// The tessellation a key records (nullopt for keys of untessellated formats and older keys).
std::optional<Tessellation> tessellationOfKey(const std::string& key);

// Throws InputError(file, ...) unless `info` was computed from the model with this key. When the
// file is the same and only the tessellation differs, the message says which deflection (and
// angle) the information was made with and the options that load the model that way.
void checkModelKey(const StaticInfo& info, const std::string& file, const std::string& key);

}  // namespace dismantle
