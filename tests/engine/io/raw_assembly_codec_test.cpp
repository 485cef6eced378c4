// The reader process's result (engine/io/raw_assembly_codec.h): every field comes back bit for
// bit, a mesh shared by parts is sent once, and whatever a broken child could write instead (cut
// short, bits flipped, counts past the limits, indices past their arrays) is an InputError
// "the reader process sent a malformed result: ...", never a crash or a huge allocation.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "engine/core/error.h"
#include "engine/io/raw_assembly_codec.h"

using namespace dismantle;

namespace {

constexpr std::uint64_t kPlenty = std::uint64_t{1} << 30;

template <class A, class B>
bool sameBits(const A& a, const B& b) {
  static_assert(sizeof(A) == sizeof(B));
  return std::memcmp(&a, &b, sizeof(A)) == 0;
}

Mesh tetrahedron(double scale) {
  Mesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(scale, 0, 0), Vec3(0, scale, 0), Vec3(0, 0, scale)};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

// Doubles a text format would not keep: -0, a subnormal, a NaN with a payload, 1/3.
RawAssembly sample() {
  RawAssembly raw;
  raw.format = "step";
  raw.warnings = {"part 'nut_1': shell 1 of 1 is not closed", ""};
  RawPart a;
  a.name = "nut_1";
  a.mesh = tetrahedron(1.0 / 3.0);
  a.mesh.vertices[0] = Vec3(-0.0, std::numeric_limits<double>::denorm_min(), 1e300);
  a.R << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  a.t = Vec3(1.0 / 3.0, -0.0, std::bit_cast<double>(std::uint64_t{0x7ff8000000000123}));
  a.precision = 0x1p-24;
  a.enclosing = {{std::numeric_limits<std::uint64_t>::max(), "rod-assembly_1"}, {7, std::string("a\0b", 3)}};
  RawPart b = a;  // another instance: the same mesh, placed elsewhere
  b.name = "nut_2";
  b.t = Vec3(5, 6, 7);
  b.enclosing.pop_back();
  RawPart c;
  c.name = "plate";
  c.mesh = tetrahedron(2);
  raw.parts = {a, b, c};
  return raw;
}

void checkSame(const RawAssembly& x, const RawAssembly& y) {
  CHECK(x.format == y.format);
  CHECK(x.warnings == y.warnings);
  REQUIRE(x.parts.size() == y.parts.size());
  for (std::size_t i = 0; i < x.parts.size(); ++i) {
    const RawPart &p = x.parts[i], &q = y.parts[i];
    CAPTURE(i);
    CHECK(p.name == q.name);
    REQUIRE(p.mesh.vertices.size() == q.mesh.vertices.size());
    for (std::size_t v = 0; v < p.mesh.vertices.size(); ++v) CHECK(sameBits(p.mesh.vertices[v], q.mesh.vertices[v]));
    CHECK(p.mesh.triangles == q.mesh.triangles);
    CHECK(sameBits(p.R, q.R));
    CHECK(sameBits(p.t, q.t));
    CHECK(sameBits(p.precision, q.precision));
    CHECK(p.enclosing == q.enclosing);
  }
}

bool malformed(const InputError& e) { return e.problem().rfind("the reader process sent a malformed result: ", 0) == 0; }

// The decoder's answer to `bytes`: "" when it decoded, else its problem (an InputError's only).
std::string problemOf(std::string_view bytes, const LoadOptions& limits = {}, std::uint64_t maxBytes = kPlenty) {
  try {
    decodeRawAssembly(bytes, "model.stp", limits, maxBytes);
    return "";
  } catch (const InputError& e) {
    CHECK(e.file() == "model.stp");
    CHECK(malformed(e));
    return e.problem();
  }
}

}  // namespace

TEST_CASE("the reader result round-trips every field bit for bit and sends a shared mesh once") {
  const RawAssembly raw = sample();
  const std::string bytes = encodeRawAssembly(raw);
  checkSame(decodeRawAssembly(bytes, "model.stp", {}, kPlenty), raw);
  // Two parts share the tetrahedron: one bit more in the second copy is a third mesh on the wire.
  RawAssembly distinct = raw;
  distinct.parts[1].mesh.vertices[3].x() = std::nextafter(distinct.parts[1].mesh.vertices[3].x(), 1.0);
  const std::string longer = encodeRawAssembly(distinct);
  CHECK(longer.size() == bytes.size() + 16 + 4 * 24 + 4 * 12);
  checkSame(decodeRawAssembly(longer, "model.stp", {}, kPlenty), distinct);
}

// A STEP shape without geometry gives a part with no mesh (buildAssembly drops it with a warning).
TEST_CASE("a part without vertices or triangles round-trips") {
  RawAssembly raw = sample();
  raw.parts[2].mesh = Mesh();
  checkSame(decodeRawAssembly(encodeRawAssembly(raw), "model.stp", {}, kPlenty), raw);
}

TEST_CASE("every cut of a reader result is a malformed-result error") {
  const std::string bytes = encodeRawAssembly(sample());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    CAPTURE(n);
    CHECK_FALSE(problemOf(std::string_view(bytes).substr(0, n)).empty());
  }
  CHECK(problemOf(bytes + '\0').find("1 bytes after the parts") != std::string::npos);
}

TEST_CASE("every flipped bit of a reader result decodes within the limits or is a malformed-result error") {
  const std::string bytes = encodeRawAssembly(sample());
  LoadOptions limits;
  limits.maxParts = 3;
  limits.maxTriangles = 12;
  std::size_t headerRefused = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i)
    for (int bit = 0; bit < 8; ++bit) {
      std::string flipped = bytes;
      flipped[i] = static_cast<char>(flipped[i] ^ (1 << bit));
      CAPTURE(i);
      CAPTURE(bit);
      try {
        const RawAssembly raw = decodeRawAssembly(flipped, "model.stp", limits, 4096);
        std::size_t triangles = 0;
        for (const RawPart& p : raw.parts) {
          triangles += p.mesh.triangles.size();
          for (const Tri& t : p.mesh.triangles)
            for (std::uint32_t v : t) CHECK(v < p.mesh.vertices.size());
        }
        CHECK(raw.parts.size() <= limits.maxParts);
        CHECK(triangles <= limits.maxTriangles);
      } catch (const InputError& e) {
        CHECK(malformed(e));
        headerRefused += i < 8;
      }
    }
  CHECK(headerRefused == 8 * 8);  // every flip in the magic and the version
}

TEST_CASE("a reader result's counts, indices and sizes are checked against its bytes and the limits") {
  const RawAssembly raw = sample();
  const std::string bytes = encodeRawAssembly(raw);
  LoadOptions fewParts;
  fewParts.maxParts = 2;
  CHECK(problemOf(bytes, fewParts).find("3 parts, more than the limit of 2") != std::string::npos);
  LoadOptions fewTriangles;
  fewTriangles.maxTriangles = 11;  // the three parts have 12, the two distinct meshes 8
  CHECK(problemOf(bytes, fewTriangles).find("more than 11 triangles in its parts") != std::string::npos);
  CHECK(problemOf(bytes, {}, 500).find("decoding it would take more than 500 bytes") != std::string::npos);

  // Layout: "DRAW", version, "step" (length + 4), 2 warnings (count, length + text, length 0),
  // 2 meshes (count), then the first mesh's vertex count (8 bytes, little-endian).
  std::string huge = bytes;
  const std::size_t vertexCount = 4 + 4 + 5 + 1 + 1 + std::string("part 'nut_1': shell 1 of 1 is not closed").size() + 1 + 1;
  REQUIRE(huge[vertexCount] == 4);
  huge[vertexCount + 7] = 0x10;  // 2^60 + 4 vertices
  CHECK(problemOf(huge).find("is longer than the bytes left") != std::string::npos);

  std::string pastMeshes = bytes;  // the plate's mesh index, after its name
  const std::size_t plate = pastMeshes.rfind("plate");
  REQUIRE(pastMeshes[plate + 5] == 1);
  pastMeshes[plate + 5] = 2;
  CHECK(problemOf(pastMeshes).find("part 2 refers to mesh 2 of 2") != std::string::npos);

  RawAssembly badIndex = raw;
  badIndex.parts[2].mesh.triangles[3][1] = 4;
  CHECK(problemOf(encodeRawAssembly(badIndex)).find("triangle 3 refers to vertex 4 of 4") != std::string::npos);
  RawAssembly badPrecision = raw;
  badPrecision.parts[0].precision = std::nan("");
  CHECK(problemOf(encodeRawAssembly(badPrecision)).find("part 0 has precision") != std::string::npos);

  std::string other = bytes;
  other[0] = 'X';
  CHECK(problemOf(other).find("does not start with DRAW") != std::string::npos);
  other = bytes;
  other[4] = 9;
  CHECK(problemOf(other).find("version 9, expected 1") != std::string::npos);
}

// Found by fuzz_reader_result (seeds/reader_result/overflowing_size.bin): finite coordinates near
// ±1e308 made the part's size infinite, and its size class an out-of-range conversion.
TEST_CASE("a decoded part too large to compute with is refused when the assembly is built") {
  RawAssembly raw = sample();
  raw.parts = {raw.parts[2]};  // the plate, of ordinary numbers but for these two
  raw.parts[0].mesh.vertices[1].x() = 1.7e308;
  raw.parts[0].mesh.vertices[2].x() = -1.7e308;
  const RawAssembly decoded = decodeRawAssembly(encodeRawAssembly(raw), "model.stp", {}, kPlenty);
  CHECK_THROWS_WITH_AS(assembleRawAssembly(decoded, "model.stp", {}),
                       "model.stp: part 'plate': coordinates too large (its size overflows)", InputError);
}
