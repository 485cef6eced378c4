#include "engine/io/save.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "engine/io/gltf_writer.h"
#include "engine/io/inventor_writer.h"
#include "engine/io/obj_writer.h"

namespace dismantle {

void saveAssembly(const Assembly& as, const std::string& path) {
  namespace fs = std::filesystem;
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".iv" && ext != ".obj" && ext != ".gltf" && ext != ".glb")
    throw Error(path + ": cannot save as '" + ext + "' (expected .iv, .obj, .gltf or .glb)");
  const std::string tmp = path + ".partial";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot open for writing");
    if (ext == ".iv") writeInventor(out, as);
    else if (ext == ".obj") writeObj(out, as);
    else if (ext == ".gltf") writeGltf(out, as);
    else writeGlb(out, as);
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw Error(path + ": writing failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(path + ": cannot replace the file: " + ec.message());
  }
}

}  // namespace dismantle
