#include "engine/io/raw_assembly_codec.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <functional>
#include <unordered_map>

#include "engine/core/error.h"
#include "engine/store/byte_codec.h"

namespace dismantle {
namespace {

constexpr char kMagic[] = "DRAW";
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kVertexBytes = 3 * sizeof(double), kTriangleBytes = 3 * sizeof(std::uint32_t);
// Bulk arrays are copied as they lie in memory when that is the wire's (little-endian) order.
constexpr bool kBulk = std::endian::native == std::endian::little && sizeof(Vec3) == kVertexBytes &&
                       sizeof(Tri) == kTriangleBytes;

std::string_view bytesOf(const Mesh& m, bool triangles) {
  return triangles ? std::string_view(reinterpret_cast<const char*>(m.triangles.data()), m.triangles.size() * kTriangleBytes)
                   : std::string_view(reinterpret_cast<const char*>(m.vertices.data()), m.vertices.size() * kVertexBytes);
}

void writeMesh(store::ByteWriter& w, const Mesh& m) {
  w.fixed64(m.vertices.size());
  w.fixed64(m.triangles.size());
  if constexpr (kBulk) {
    w.raw(bytesOf(m, false));
    w.raw(bytesOf(m, true));
  } else {
    for (const Vec3& v : m.vertices)
      for (int k = 0; k < 3; ++k) w.f64(v[k]);
    for (const Tri& t : m.triangles)
      for (std::uint32_t i : t) w.fixed32(i);
  }
}

// Distinct meshes by content, bit for bit: parts that share one refer to its index.
class MeshTable {
 public:
  std::uint32_t indexOf(const Mesh& m) {
    const std::size_t h = std::hash<std::string_view>{}(bytesOf(m, false)) ^ (std::hash<std::string_view>{}(bytesOf(m, true)) << 1);
    auto [first, last] = byHash_.equal_range(h);
    for (auto it = first; it != last; ++it)
      if (same(*meshes_[it->second], m)) return it->second;
    const auto index = static_cast<std::uint32_t>(meshes_.size());
    meshes_.push_back(&m);
    byHash_.emplace(h, index);
    return index;
  }
  const std::vector<const Mesh*>& meshes() const { return meshes_; }

 private:
  static bool same(const Mesh& a, const Mesh& b) {
    return bytesOf(a, false) == bytesOf(b, false) && bytesOf(a, true) == bytesOf(b, true);
  }
  std::vector<const Mesh*> meshes_;
  std::unordered_multimap<std::size_t, std::uint32_t> byHash_;
};

constexpr char kMalformed[] = "the reader process sent a malformed result: ";

class Decoder {
 public:
  Decoder(std::string_view bytes, const std::string& file, const LoadOptions& limits, std::uint64_t maxDecodedBytes)
      : r_(bytes, file, kMalformed), limits_(limits), maxBytes_(maxDecodedBytes) {}

  RawAssembly decode() {
    if (r_.bytes(4, "the header") != std::string_view(kMagic, 4)) r_.fail("it does not start with DRAW");
    if (const std::uint32_t v = r_.fixed32("the version"); v != kVersion)
      r_.fail("version " + std::to_string(v) + ", expected " + std::to_string(kVersion));
    RawAssembly raw;
    raw.format = r_.str("the format");
    raw.warnings.resize(counted("the warnings", 1, sizeof(std::string)));
    for (std::string& w : raw.warnings) w = r_.str("a warning");
    std::vector<Mesh> meshes(counted("the meshes", 16, sizeof(Mesh)));  // each at least its two counts
    for (Mesh& m : meshes) readMesh(m);
    // Each part at least: its name's length, its mesh, 13 doubles and its enclosing nodes' count.
    const std::size_t parts = counted("the parts", 3 + 13 * sizeof(double), sizeof(RawPart));
    if (parts > limits_.maxParts)
      r_.fail(std::to_string(parts) + " parts, more than the limit of " + std::to_string(limits_.maxParts));
    raw.parts.resize(parts);
    std::uint64_t triangles = 0;
    for (std::size_t i = 0; i < parts; ++i) {
      RawPart& p = raw.parts[i];
      p.name = r_.str("a part's name");
      const std::uint64_t mesh = r_.varint("a part's mesh");
      if (mesh >= meshes.size())
        r_.fail("part " + std::to_string(i) + " refers to mesh " + std::to_string(mesh) + " of " + std::to_string(meshes.size()));
      // Each part gets its own copy (buildAssembly works on them), bounded before it is made; the
      // readers count instances' triangles against the limit too.
      const Mesh& m = meshes[mesh];
      triangles += m.triangles.size();
      if (triangles > limits_.maxTriangles)
        r_.fail("more than " + std::to_string(limits_.maxTriangles) + " triangles in its parts (the limit)");
      charge(m.vertices.size() * kVertexBytes + m.triangles.size() * kTriangleBytes);
      p.mesh = m;
      for (int k = 0; k < 9; ++k) p.R(k % 3, k / 3) = r_.f64("a part's rotation");
      for (int k = 0; k < 3; ++k) p.t[k] = r_.f64("a part's translation");
      p.precision = r_.f64("a part's precision");
      if (!(std::isfinite(p.precision) && p.precision >= 0))
        r_.fail("part " + std::to_string(i) + " has precision " + std::to_string(p.precision));
      p.enclosing.resize(counted("a part's enclosing nodes", 2, sizeof(RawAssemblyNode)));
      for (RawAssemblyNode& node : p.enclosing) {
        node.id = r_.varint("an enclosing node's id");
        node.name = r_.str("an enclosing node's name");
      }
    }
    if (!r_.atEnd()) r_.fail(std::to_string(r_.left()) + " bytes after the parts");
    return raw;
  }

 private:
  // The memory the decoded result takes, checked before each allocation.
  void charge(std::uint64_t bytes) {
    used_ += bytes;
    if (used_ > maxBytes_) r_.fail("decoding it would take more than " + std::to_string(maxBytes_) + " bytes");
  }

  // A count of elements of at least minBytes each on the wire and `memory` bytes each decoded.
  std::size_t counted(const char* what, std::size_t minBytes, std::size_t memory) {
    const std::size_t n = r_.count(what, minBytes);
    charge(std::uint64_t{n} * memory);
    return n;
  }

  void readMesh(Mesh& m) {
    const std::uint64_t vertices = r_.fixed64("a mesh's vertex count"), triangles = r_.fixed64("a mesh's triangle count");
    if (vertices > r_.left() / kVertexBytes || triangles > (r_.left() - vertices * kVertexBytes) / kTriangleBytes)
      r_.fail("a mesh of " + std::to_string(vertices) + " vertices and " + std::to_string(triangles) +
              " triangles is longer than the bytes left");
    if (triangles > limits_.maxTriangles)
      r_.fail("a mesh of " + std::to_string(triangles) + " triangles, more than the limit of " +
              std::to_string(limits_.maxTriangles));
    charge(vertices * kVertexBytes + triangles * kTriangleBytes);
    m.vertices.resize(vertices);
    m.triangles.resize(triangles);
    if constexpr (kBulk) {
      copyInto(m.vertices.data(), r_.bytes(vertices * kVertexBytes, "vertices"));
      copyInto(m.triangles.data(), r_.bytes(triangles * kTriangleBytes, "triangles"));
    } else {
      for (Vec3& v : m.vertices)
        for (int k = 0; k < 3; ++k) v[k] = r_.f64("a vertex");
      for (Tri& t : m.triangles)
        for (std::uint32_t& i : t) i = r_.fixed32("a triangle");
    }
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
      for (std::uint32_t i : m.triangles[t])
        if (i >= vertices)
          r_.fail("triangle " + std::to_string(t) + " refers to vertex " + std::to_string(i) + " of " +
                  std::to_string(vertices));
  }

  // An empty array's data() may be null, which memcpy must not be given even for 0 bytes.
  static void copyInto(void* to, std::string_view from) {
    if (!from.empty()) std::memcpy(to, from.data(), from.size());
  }

  store::ByteReader r_;
  const LoadOptions& limits_;
  std::uint64_t maxBytes_, used_ = 0;
};

}  // namespace

std::string encodeRawAssembly(const RawAssembly& raw) {
  MeshTable table;
  std::vector<std::uint32_t> meshOf;
  meshOf.reserve(raw.parts.size());
  for (const RawPart& p : raw.parts) meshOf.push_back(table.indexOf(p.mesh));
  store::ByteWriter w;
  w.raw(std::string_view(kMagic, 4));
  w.fixed32(kVersion);
  w.str(raw.format);
  w.varint(raw.warnings.size());
  for (const std::string& s : raw.warnings) w.str(s);
  w.varint(table.meshes().size());
  for (const Mesh* m : table.meshes()) writeMesh(w, *m);
  w.varint(raw.parts.size());
  for (std::size_t i = 0; i < raw.parts.size(); ++i) {
    const RawPart& p = raw.parts[i];
    w.str(p.name);
    w.varint(meshOf[i]);
    for (int k = 0; k < 9; ++k) w.f64(p.R(k % 3, k / 3));
    for (int k = 0; k < 3; ++k) w.f64(p.t[k]);
    w.f64(p.precision);
    w.varint(p.enclosing.size());
    for (const RawAssemblyNode& node : p.enclosing) {
      w.varint(node.id);
      w.str(node.name);
    }
  }
  return w.take();
}

RawAssembly decodeRawAssembly(std::string_view bytes, const std::string& file, const LoadOptions& limits,
                              std::uint64_t maxDecodedBytes) {
  return Decoder(bytes, file, limits, maxDecodedBytes).decode();
}

void throwMalformedResult(const std::string& file, const std::string& what) {
  throw InputError(file, kMalformed + what);
}

}  // namespace dismantle
