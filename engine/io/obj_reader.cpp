#include "engine/io/obj_reader.h"

#include <tiny_obj_loader.h>

#include <unordered_map>

#include "engine/core/error.h"

namespace dismantle {

std::vector<RawPart> readObjParts(const std::string& path, const LoadOptions& options) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config)) {
    std::string err = reader.Error();
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    throw InputError(path, "not a readable OBJ file" + (err.empty() ? std::string() : ": " + err));
  }
  const auto& attrib = reader.GetAttrib();
  const auto& shapes = reader.GetShapes();
  std::size_t total = 0;
  for (const auto& s : shapes) total += s.mesh.num_face_vertices.size();
  if (total > options.maxTriangles)
    throw InputError(path, std::to_string(total) + " triangles exceed the limit of " + std::to_string(options.maxTriangles));
  if (shapes.size() > options.maxParts)
    throw InputError(path, std::to_string(shapes.size()) + " parts exceed the limit of " + std::to_string(options.maxParts));
  const std::size_t nv = attrib.vertices.size() / 3;
  std::vector<RawPart> parts;
  for (const auto& s : shapes) {
    RawPart p;
    p.name = s.name;
    std::unordered_map<int, std::uint32_t> remap;  // global vertex index -> local
    for (std::size_t f = 0; f < s.mesh.num_face_vertices.size(); ++f) {
      if (s.mesh.num_face_vertices[f] != 3) throw InputError(path, "face is not a triangle after triangulation");
      Tri t{};
      for (int k = 0; k < 3; ++k) {
        const int vi = s.mesh.indices[3 * f + k].vertex_index;
        if (vi < 0 || static_cast<std::size_t>(vi) >= nv)
          throw InputError(path, "part '" + s.name + "': face refers to a missing vertex");
        auto [it, inserted] = remap.try_emplace(vi, static_cast<std::uint32_t>(p.mesh.vertices.size()));
        if (inserted) p.mesh.vertices.emplace_back(attrib.vertices[3 * vi], attrib.vertices[3 * vi + 1], attrib.vertices[3 * vi + 2]);
        t[k] = it->second;
      }
      p.mesh.triangles.push_back(t);
    }
    parts.push_back(std::move(p));
  }
  return parts;
}

}  // namespace dismantle
