#include "engine/io/load.h"

#include <algorithm>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/io/obj_reader.h"

namespace dismantle {

Assembly loadAssembly(const std::string& path, const LoadOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "no such file");
  if (fs::is_directory(path, ec)) throw InputError(path, "is a directory, not a model file");
  if (fs::file_size(path, ec) == 0) throw InputError(path, "file is empty");
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj") return buildAssembly(readObjParts(path, options), path, "obj");
  throw InputError(path, "unsupported file type '" + ext + "' (expected .iv, .wrl, .obj, .gltf or .glb)");
}

}  // namespace dismantle
