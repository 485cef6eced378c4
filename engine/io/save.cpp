#include "engine/io/save.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "engine/core/error.h"
#include "engine/io/gltf_writer.h"
#include "engine/io/inventor_writer.h"
#include "engine/io/obj_writer.h"
#include "engine/store/atomic_file.h"

namespace dismantle {

void saveAssembly(const Assembly& as, const std::string& path) {
  namespace fs = std::filesystem;
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".iv" && ext != ".obj" && ext != ".gltf" && ext != ".glb")
    throw Error(path + ": cannot save as '" + ext + "' (expected .iv, .obj, .gltf or .glb)");
  // Rendered in memory, then store::writeFileAtomically (temporary file, fsync, rename, directory
  // fsync): a kill -9 or power loss at any moment leaves the previous file or the new one.
  std::ostringstream out;
  if (ext == ".iv") writeInventor(out, as);
  else if (ext == ".obj") writeObj(out, as);
  else if (ext == ".gltf") writeGltf(out, as);
  else writeGlb(out, as);
  store::writeFileAtomically(path, out.str());
}

}  // namespace dismantle
