#include "engine/io/gltf_reader.h"

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>

#include "engine/core/error.h"
#include "engine/io/file_bytes.h"
#include "engine/io/scene_parts.h"

namespace dismantle {
namespace {

// Geometry is all we need: images are never decoded (nor their absence an error).
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

class GltfScene {
 public:
  GltfScene(const tinygltf::Model& model, const std::string& file, const LoadOptions& options,
            std::vector<std::string>* warnings)
      : m_(model), file_(file), options_(options), warnings_(warnings) {}

  std::vector<ShapeOccurrence> occurrences() {
    std::vector<int> roots = sceneRoots();
    // Count before decoding anything: parts and triangles of the whole scene (instances included).
    onPath_.assign(m_.nodes.size(), false);
    for (int r : roots) countNode(r, 0);
    if (instances_ > options_.maxParts)
      fail(std::to_string(instances_) + " mesh instances exceed the limit of " + std::to_string(options_.maxParts) + " parts");
    if (triangles_ > options_.maxTriangles)
      fail("about " + std::to_string(triangles_) + " triangles exceed the limit of " + std::to_string(options_.maxTriangles));
    std::vector<ShapeOccurrence> out;
    std::vector<SceneStep> path;
    for (std::size_t i = 0; i < roots.size(); ++i) walk(roots[i], static_cast<int>(i), Eigen::Matrix4d::Identity(), path, out);
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const { throw InputError(file_, problem); }
  void warn(const std::string& w) const {
    if (warnings_) warnings_->push_back(w);
  }

  std::vector<int> sceneRoots() const {
    if (!m_.scenes.empty()) {
      int s = m_.defaultScene;
      if (s < 0 || s >= static_cast<int>(m_.scenes.size())) s = 0;
      return m_.scenes[s].nodes;
    }
    // No scene: every node that is nobody's child is a root.
    std::vector<bool> isChild(m_.nodes.size(), false);
    for (const tinygltf::Node& n : m_.nodes)
      for (int c : n.children)
        if (c >= 0 && c < static_cast<int>(m_.nodes.size())) isChild[c] = true;
    std::vector<int> roots;
    for (std::size_t i = 0; i < m_.nodes.size(); ++i)
      if (!isChild[i]) roots.push_back(static_cast<int>(i));
    return roots;
  }

  void checkNode(int n, int depth) const {
    if (n < 0 || n >= static_cast<int>(m_.nodes.size())) fail("node index " + std::to_string(n) + " is out of range");
    if (depth > 1000) fail("the node hierarchy is deeper than 1000 levels");
    if (onPath_[n]) fail("node " + std::to_string(n) + " is its own ancestor (a cycle in the node hierarchy)");
    const int mesh = m_.nodes[n].mesh;
    if (mesh >= static_cast<int>(m_.meshes.size()))
      fail("node " + std::to_string(n) + " refers to mesh " + std::to_string(mesh) + ", which does not exist");
  }

  // Triangles a mesh will give, from accessor counts alone (no buffer access).
  std::size_t meshTriangleEstimate(int mesh) const {
    std::size_t t = 0;
    for (const tinygltf::Primitive& p : m_.meshes[mesh].primitives) {
      std::size_t n = 0;
      if (p.indices >= 0 && p.indices < static_cast<int>(m_.accessors.size())) {
        n = m_.accessors[p.indices].count;
      } else if (auto it = p.attributes.find("POSITION"); it != p.attributes.end() && it->second >= 0 &&
                                                         it->second < static_cast<int>(m_.accessors.size())) {
        n = m_.accessors[it->second].count;
      }
      t += p.mode == TINYGLTF_MODE_TRIANGLES ? n / 3 : (n >= 2 ? n - 2 : 0);
    }
    return t;
  }

  void countNode(int n, int depth) {
    checkNode(n, depth);
    const tinygltf::Node& node = m_.nodes[n];
    if (node.mesh >= 0) {
      ++instances_;
      triangles_ += meshTriangleEstimate(node.mesh);
      // Stop early: a tiny file can instance a mesh a billion times through a deep tree.
      if (instances_ > options_.maxParts || triangles_ > options_.maxTriangles) return;
    }
    onPath_[n] = true;
    for (int c : node.children) countNode(c, depth + 1);
    onPath_[n] = false;
  }

  Eigen::Matrix4d localMatrix(int n) const {
    const tinygltf::Node& node = m_.nodes[n];
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    if (node.matrix.size() == 16) {
      M = Eigen::Map<const Eigen::Matrix4d>(node.matrix.data());  // column-major, like glTF
    } else {
      Eigen::Affine3d a = Eigen::Affine3d::Identity();
      if (node.translation.size() == 3) a.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
      if (node.rotation.size() == 4) {
        Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        if (!(q.norm() > 0)) fail("node " + std::to_string(n) + " has a zero rotation quaternion");
        a.rotate(q.normalized());
      }
      if (node.scale.size() == 3) a.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
      M = a.matrix();
    }
    if (!M.allFinite()) fail("node " + std::to_string(n) + " has a non-finite transform");
    return M;
  }

  void walk(int n, int child, const Eigen::Matrix4d& parent, std::vector<SceneStep>& path, std::vector<ShapeOccurrence>& out) {
    checkNode(n, static_cast<int>(path.size()));
    const tinygltf::Node& node = m_.nodes[n];
    const Eigen::Matrix4d world = parent * localMatrix(n);
    path.push_back({child, node.name, false});
    if (node.mesh >= 0) {
      ShapeOccurrence o;
      o.path = path;
      o.path.back().isShape = true;
      o.model = world;
      o.mesh = decodedMesh(node.mesh);
      o.precision = meshPrecision_[node.mesh];
      o.fallbackName = m_.meshes[node.mesh].name.empty() ? "mesh" + std::to_string(node.mesh) : m_.meshes[node.mesh].name;
      out.push_back(std::move(o));
    }
    onPath_[n] = true;
    for (std::size_t i = 0; i < node.children.size(); ++i) walk(node.children[i], static_cast<int>(i), world, path, out);
    onPath_[n] = false;
    path.pop_back();
  }

  // A bounds-checked view of an accessor's elements.
  struct View {
    const unsigned char* data = nullptr;
    std::size_t stride = 0, count = 0;
    int componentType = 0;
  };

  View view(int accessor, const std::string& what) const {
    if (accessor < 0 || accessor >= static_cast<int>(m_.accessors.size()))
      fail(what + ": accessor " + std::to_string(accessor) + " does not exist");
    const tinygltf::Accessor& a = m_.accessors[accessor];
    const std::string name = what + " (accessor " + std::to_string(accessor) + ")";
    if (a.sparse.isSparse) fail(name + ": sparse accessors are not supported");
    if (a.bufferView < 0 || a.bufferView >= static_cast<int>(m_.bufferViews.size()))
      fail(name + ": has no valid buffer view");
    const tinygltf::BufferView& bv = m_.bufferViews[a.bufferView];
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(m_.buffers.size())) fail(name + ": buffer view has no valid buffer");
    const tinygltf::Buffer& buf = m_.buffers[bv.buffer];
    const int compSize = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
    const int comps = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    if (compSize <= 0 || comps <= 0) fail(name + ": unknown component or element type");
    const std::size_t elem = static_cast<std::size_t>(compSize) * static_cast<std::size_t>(comps);
    const std::size_t stride = bv.byteStride ? bv.byteStride : elem;
    if (stride < elem) fail(name + ": byte stride " + std::to_string(stride) + " is smaller than an element");
    if (bv.byteOffset > buf.data.size() || bv.byteLength > buf.data.size() - bv.byteOffset)
      fail(name + ": buffer view runs past the end of its buffer (" + std::to_string(buf.data.size()) + " bytes)");
    View v;
    v.count = a.count;
    v.stride = stride;
    v.componentType = a.componentType;
    if (a.count == 0) return v;
    // Needed bytes = offset + stride*(count-1) + elem, compared without overflow.
    const std::size_t avail = bv.byteLength;
    const bool fits = a.byteOffset <= avail && elem <= avail - a.byteOffset &&
                      (a.count - 1) <= (avail - a.byteOffset - elem) / stride;
    if (!fits)
      fail(name + ": claims " + std::to_string(a.count) + " elements, but its buffer view holds only " +
           std::to_string(avail) + " bytes");
    v.data = buf.data.data() + bv.byteOffset + a.byteOffset;
    return v;
  }

  std::shared_ptr<const Mesh> decodedMesh(int mesh) {
    if (auto it = cache_.find(mesh); it != cache_.end()) return it->second;
    auto out = std::make_shared<Mesh>();
    const tinygltf::Mesh& gm = m_.meshes[mesh];
    const std::string meshName = "mesh " + std::to_string(mesh) + (gm.name.empty() ? "" : " '" + gm.name + "'");
    for (std::size_t pi = 0; pi < gm.primitives.size(); ++pi) {
      const tinygltf::Primitive& p = gm.primitives[pi];
      const std::string what = meshName + " primitive " + std::to_string(pi);
      if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP && p.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        warn(what + ": points/lines (mode " + std::to_string(p.mode) + ") ignored");
        continue;
      }
      auto pos = p.attributes.find("POSITION");
      if (pos == p.attributes.end()) {
        warn(what + ": no POSITION attribute, ignored");
        continue;
      }
      if (pos->second < 0 || pos->second >= static_cast<int>(m_.accessors.size()) ||
          m_.accessors[pos->second].type != TINYGLTF_TYPE_VEC3)
        fail(what + ": POSITION must be a VEC3 accessor");
      View pv = view(pos->second, what + " POSITION");
      if (pv.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && pv.componentType != TINYGLTF_COMPONENT_TYPE_DOUBLE)
        fail(what + ": POSITION must be float (quantised positions are not supported)");
      if (pv.count > std::numeric_limits<std::uint32_t>::max() || pv.count > 3 * options_.maxTriangles + 3)
        fail(what + ": " + std::to_string(pv.count) + " vertices exceed the limit");
      Mesh prim;
      prim.vertices.resize(pv.count);
      if (pv.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) meshPrecision_[mesh] = 0x1p-24;
      for (std::size_t i = 0; i < pv.count; ++i) {
        const unsigned char* e = pv.data + i * pv.stride;
        if (pv.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
          float f[3];
          std::memcpy(f, e, sizeof f);
          prim.vertices[i] = Vec3(f[0], f[1], f[2]);
        } else {
          double d[3];
          std::memcpy(d, e, sizeof d);
          prim.vertices[i] = Vec3(d[0], d[1], d[2]);
        }
      }
      std::vector<std::uint32_t> idx;
      if (p.indices >= 0) {
        View iv = view(p.indices, what + " indices");
        if (iv.count > 3 * options_.maxTriangles + 3) fail(what + ": " + std::to_string(iv.count) + " indices exceed the limit");
        idx.resize(iv.count);
        for (std::size_t i = 0; i < iv.count; ++i) {
          const unsigned char* e = iv.data + i * iv.stride;
          std::uint32_t k = 0;
          if (iv.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
            k = *e;
          } else if (iv.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
            std::uint16_t s;
            std::memcpy(&s, e, 2);
            k = s;
          } else if (iv.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
            std::memcpy(&k, e, 4);
          } else {
            fail(what + ": indices must be unsigned byte, short or int");
          }
          if (k >= pv.count)
            fail(what + ": index " + std::to_string(k) + " is out of range (" + std::to_string(pv.count) + " vertices)");
          idx[i] = k;
        }
      } else {
        idx.resize(pv.count);
        for (std::size_t i = 0; i < pv.count; ++i) idx[i] = static_cast<std::uint32_t>(i);
      }
      if (p.mode == TINYGLTF_MODE_TRIANGLES) {
        if (idx.size() % 3) warn(what + ": " + std::to_string(idx.size() % 3) + " trailing index(es) ignored");
        for (std::size_t i = 0; i + 2 < idx.size(); i += 3) prim.triangles.push_back({idx[i], idx[i + 1], idx[i + 2]});
      } else if (p.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (std::size_t i = 0; i + 2 < idx.size(); ++i)
          prim.triangles.push_back(i % 2 == 0 ? Tri{idx[i], idx[i + 1], idx[i + 2]} : Tri{idx[i + 1], idx[i], idx[i + 2]});
      } else {
        for (std::size_t i = 1; i + 1 < idx.size(); ++i) prim.triangles.push_back({idx[0], idx[i], idx[i + 1]});
      }
      out->append(prim);
    }
    cache_.emplace(mesh, out);
    return out;
  }

  const tinygltf::Model& m_;
  const std::string& file_;
  const LoadOptions& options_;
  std::vector<std::string>* warnings_;
  std::vector<bool> onPath_;
  std::size_t instances_ = 0, triangles_ = 0;
  std::map<int, std::shared_ptr<const Mesh>> cache_;
  std::map<int, double> meshPrecision_;
};

PartRule ruleFor(LoadOptions::PartLevel level) {
  switch (level) {
    case LoadOptions::PartLevel::TopLevel:
      return PartRule::TopLevel;
    case LoadOptions::PartLevel::NamedNode:
      return PartRule::NearestNamedNode;
    case LoadOptions::PartLevel::Auto:
    case LoadOptions::PartLevel::Shape:
      break;
  }
  return PartRule::EachShape;
}

}  // namespace

std::vector<RawPart> readGltfParts(const std::string& path, const LoadOptions& options, std::vector<std::string>* warnings) {
  const std::string bytes = readFileBytes(path, options);
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) throw InputError(path, "file is too large for glTF");
  const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  if (!binary) {
    std::size_t i = bytes.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
    while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
    if (i == bytes.size() || bytes[i] != '{')
      throw InputError(path, "not a glTF file: neither glTF JSON nor binary GLB (no '{' or 'glTF' header)");
  }
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skipImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const std::string baseDir = std::filesystem::path(path).parent_path().string();
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const auto size = static_cast<unsigned int>(bytes.size());
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, size, baseDir)
                         : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), size, baseDir);
  if (!ok) {
    err = trimmed(err);
    throw InputError(path, std::string(binary ? "not a readable GLB file" : "not a readable glTF file") +
                               (err.empty() ? "" : ": " + err));
  }
  if (warnings && !trimmed(warn).empty()) warnings->push_back("glTF: " + trimmed(warn));
  GltfScene scene(model, path, options, warnings);
  const std::vector<ShapeOccurrence> occ = scene.occurrences();
  if (occ.empty()) throw InputError(path, "the scene has no mesh nodes");
  return partsFromOccurrences(occ, ruleFor(options.partLevel));
}

}  // namespace dismantle
