#include "engine/io/gltf_writer.h"

#include <cstdint>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dismantle {
namespace {

constexpr int kFloat = 5126, kUnsignedInt = 5125, kArrayBuffer = 34962, kElementArrayBuffer = 34963;

std::string base64(const std::string& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out.push_back(k <= n ? alphabet[(v >> (18 - 6 * k)) & 63] : '=');
  }
  return out;
}

template <class T>
void put(std::string& bin, const T& value) {
  const auto at = bin.size();
  bin.resize(at + sizeof(T));
  std::memcpy(bin.data() + at, &value, sizeof(T));
}

// The JSON document and the binary buffer it describes (buffer 0 has no uri yet).
nlohmann::ordered_json document(const Assembly& as, std::string& bin) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["asset"] = {{"version", "2.0"}, {"generator", "dismantle"}};
  j["scene"] = 0;
  ordered_json roots = ordered_json::array(), nodes = ordered_json::array();
  for (const Part& p : as.parts) {
    const PartGroup& g = as.groups[p.group];
    ordered_json m = ordered_json::array();  // column-major
    for (int c = 0; c < 3; ++c) m.insert(m.end(), {g.R(0, c), g.R(1, c), g.R(2, c), 0.0});
    m.insert(m.end(), {p.offset.x(), p.offset.y(), p.offset.z(), 1.0});
    nodes.push_back({{"name", p.name}, {"mesh", g.mesh}, {"matrix", m}});
    roots.push_back(p.index);
  }
  j["scenes"] = ordered_json::array({{{"nodes", roots}}});
  j["nodes"] = nodes;
  ordered_json meshes = ordered_json::array(), accessors = ordered_json::array(), views = ordered_json::array();
  for (std::size_t k = 0; k < as.meshes.size(); ++k) {
    const Mesh& mesh = as.meshes[k];
    const int pos = static_cast<int>(accessors.size());
    float lo[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(), std::numeric_limits<float>::max()};
    float hi[3] = {-lo[0], -lo[1], -lo[2]};
    const std::size_t posOffset = bin.size();
    for (const Vec3& v : mesh.vertices)
      for (int a = 0; a < 3; ++a) {
        const float f = static_cast<float>(v[a]);
        lo[a] = std::min(lo[a], f);
        hi[a] = std::max(hi[a], f);
        put(bin, f);
      }
    views.push_back({{"buffer", 0}, {"byteOffset", posOffset}, {"byteLength", bin.size() - posOffset}, {"target", kArrayBuffer}});
    accessors.push_back({{"bufferView", pos},
                         {"componentType", kFloat},
                         {"count", mesh.vertices.size()},
                         {"type", "VEC3"},
                         {"min", {lo[0], lo[1], lo[2]}},
                         {"max", {hi[0], hi[1], hi[2]}}});
    const std::size_t idxOffset = bin.size();
    for (const Tri& t : mesh.triangles)
      for (std::uint32_t i : t) put(bin, i);
    views.push_back({{"buffer", 0}, {"byteOffset", idxOffset}, {"byteLength", bin.size() - idxOffset}, {"target", kElementArrayBuffer}});
    accessors.push_back({{"bufferView", pos + 1}, {"componentType", kUnsignedInt}, {"count", 3 * mesh.triangles.size()}, {"type", "SCALAR"}});
    meshes.push_back({{"name", "mesh" + std::to_string(k)},
                      {"primitives", ordered_json::array({{{"attributes", {{"POSITION", pos}}}, {"indices", pos + 1}, {"mode", 4}}})}});
  }
  j["meshes"] = meshes;
  j["accessors"] = accessors;
  j["bufferViews"] = views;
  j["buffers"] = ordered_json::array({{{"byteLength", bin.size()}}});
  return j;
}

}  // namespace

void writeGltf(std::ostream& out, const Assembly& as) {
  std::string bin;
  nlohmann::ordered_json j = document(as, bin);
  j["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(bin);
  out << j.dump(1) << "\n";
}

void writeGlb(std::ostream& out, const Assembly& as) {
  std::string bin;
  std::string json = document(as, bin).dump();
  while (json.size() % 4) json.push_back(' ');
  while (bin.size() % 4) bin.push_back('\0');
  const std::uint32_t total = static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size());
  std::string glb = "glTF";
  put(glb, std::uint32_t{2});
  put(glb, total);
  put(glb, static_cast<std::uint32_t>(json.size()));
  put(glb, std::uint32_t{0x4E4F534A});  // "JSON"
  glb += json;
  put(glb, static_cast<std::uint32_t>(bin.size()));
  put(glb, std::uint32_t{0x004E4942});  // "BIN\0"
  glb += bin;
  out.write(glb.data(), static_cast<std::streamsize>(glb.size()));
}

}  // namespace dismantle
