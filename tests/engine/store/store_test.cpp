// The static-information file: exact round trips, and every kind of bad file refused clearly.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "engine/core/error.h"
#include "engine/store/atomic_file.h"
#include "engine/store/byte_codec.h"
#include "engine/store/content_hash.h"
#include "engine/store/static_info_file.h"
#include "random_static_info_util.h"

using namespace dismantle;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("dismantle_store_test_" + std::to_string(std::random_device{}()));
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(path), fs::directory_iterator())); }
};

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Puts a correct checksum on tampered payload bytes, so the decoder itself must catch them.
void fixChecksum(std::string& bytes) {
  const std::uint64_t h = store::fnv1a64(std::string_view(bytes).substr(kStaticInfoHeaderBytes));
  for (int k = 0; k < 8; ++k) bytes[24 + k] = static_cast<char>(h >> (8 * k));
}

// Either an InputError or a StaticInfo that passes validation: never a crash or another exception.
void expectCleanOutcome(const std::string& bytes) {
  try {
    StaticInfo info = decodeStaticInfo(bytes, "f.dsi");
    CHECK(validateStaticInfo(info).empty());
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).rfind("f.dsi: ", 0) == 0);
  }
}

}  // namespace

TEST_CASE("random static information round-trips bit for bit, in memory and through a file") {
  std::mt19937_64 rng(20261213);
  TempDir dir;
  for (int trial = 0; trial < 300; ++trial) {
    StaticInfo info = testing::randomStaticInfo(rng);
    REQUIRE_MESSAGE(validateStaticInfo(info).empty(), validateStaticInfo(info));
    const std::string bytes = encodeStaticInfo(info);
    CHECK(testing::firstDifference(info, decodeStaticInfo(bytes, "mem")) == "");
    const std::string path = dir.file("model.dsi");
    writeStaticInfo(path, info);
    StaticInfo back = readStaticInfo(path, info.modelHash);
    CHECK(testing::firstDifference(info, back) == "");
    CHECK(encodeStaticInfo(back) == bytes);  // the encoding is canonical
  }
  CHECK(dir.entries() == 1);  // no temporary files left behind
}

TEST_CASE("every truncation is refused with the file name") {
  std::mt19937_64 rng(7);
  StaticInfo info = testing::randomStaticInfo(rng, 6);
  const std::string bytes = encodeStaticInfo(info);
  for (std::size_t n = 0; n < bytes.size(); ++n)
    CHECK_THROWS_AS(decodeStaticInfo(std::string_view(bytes).substr(0, n), "f.dsi"), InputError);
  CHECK_THROWS_WITH(decodeStaticInfo(std::string_view(bytes).substr(0, bytes.size() - 1), "f.dsi"),
                    doctest::Contains("f.dsi: truncated"));
  CHECK_THROWS_WITH(decodeStaticInfo(bytes + "x", "f.dsi"), doctest::Contains("trailing"));
}

TEST_CASE("every flipped bit is refused (checksum, magic, version, lengths)") {
  std::mt19937_64 rng(8);
  const std::string bytes = encodeStaticInfo(testing::randomStaticInfo(rng, 5));
  for (std::size_t k = 0; k < bytes.size(); ++k)
    for (int bit = 0; bit < 8; bit += 3) {
      std::string bad = bytes;
      bad[k] = static_cast<char>(bad[k] ^ (1 << bit));
      CHECK_THROWS_AS(decodeStaticInfo(bad, "f.dsi"), InputError);
    }
  std::string bad = bytes;
  bad[kStaticInfoHeaderBytes + 3] ^= 0x10;
  CHECK_THROWS_WITH(decodeStaticInfo(bad, "f.dsi"), doctest::Contains("checksum"));
  CHECK_THROWS_WITH(decodeStaticInfo("hello world, not ours at all", "f.dsi"), doctest::Contains("wrong magic"));
}

TEST_CASE("a different format version is refused and says which") {
  std::mt19937_64 rng(9);
  std::string bytes = encodeStaticInfo(testing::randomStaticInfo(rng, 3));
  bytes[8] = static_cast<char>(StaticInfo::kFormatVersion + 1);
  const std::string expected = "format version " + std::to_string(StaticInfo::kFormatVersion + 1);
  CHECK_THROWS_WITH(decodeStaticInfo(bytes, "f.dsi"), doctest::Contains(expected.c_str()));
  // Version 2 (before the tolerance τ) is refused with the way out, not misread.
  bytes[8] = 2;
  CHECK_THROWS_WITH(decodeStaticInfo(bytes, "f.dsi"), doctest::Contains("version 2, this build reads version 3; run `dismantle preprocess` again"));
}

TEST_CASE("tampered payloads with a correct checksum decode or fail cleanly, never crash") {
  std::mt19937_64 rng(10);
  for (int trial = 0; trial < 40; ++trial) {
    const std::string bytes = encodeStaticInfo(testing::randomStaticInfo(rng, 8));
    const std::size_t payload = bytes.size() - kStaticInfoHeaderBytes;
    for (int m = 0; m < 50; ++m) {
      std::string bad = bytes;
      const int edits = std::uniform_int_distribution<int>(1, 4)(rng);
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = kStaticInfoHeaderBytes + rng() % payload;
        bad[at] = static_cast<char>(rng() % 3 == 0 ? 0xff : rng());  // 0xff: continuation bytes inflate lengths
      }
      fixChecksum(bad);
      expectCleanOutcome(bad);
    }
  }
}

TEST_CASE("absurd length fields are refused before anything is allocated") {
  store::ByteWriter w;
  w.f64(0.02);
  w.svarint(20);
  w.f64(1e-3);  // crack tolerance
  w.f64(3.0);   // tolerance τ (format 3)
  w.f64(2.0);
  w.svarint(5);
  w.f64(0.1);
  w.svarint(255);
  w.varint(std::uint64_t{1} << 62);  // "fixed part names": 4.6e18 strings
  std::string bytes(kStaticInfoMagic);
  bytes.append(24, '\0');
  bytes[8] = static_cast<char>(StaticInfo::kFormatVersion);
  const std::uint64_t len = w.bytes().size();
  for (int k = 0; k < 8; ++k) bytes[16 + k] = static_cast<char>(len >> (8 * k));
  bytes += w.bytes();
  fixChecksum(bytes);
  CHECK_THROWS_WITH(decodeStaticInfo(bytes, "f.dsi"), doctest::Contains("exceeds the file"));
}

TEST_CASE("reading refuses missing, foreign and stale files") {
  TempDir dir;
  CHECK_THROWS_WITH_AS(readStaticInfo(dir.file("missing.dsi")), doctest::Contains("missing.dsi: cannot open"), InputError);
  CHECK_THROWS_WITH_AS(readStaticInfo(dir.path.string()), doctest::Contains("is a directory"), InputError);
  writeBytes(dir.file("empty.dsi"), "");
  CHECK_THROWS_AS(readStaticInfo(dir.file("empty.dsi")), InputError);
  CHECK_FALSE(isStaticInfoFile(dir.file("empty.dsi")));
  CHECK_FALSE(isStaticInfoFile(dir.file("missing.dsi")));

  std::mt19937_64 rng(11);
  StaticInfo info = testing::randomStaticInfo(rng, 4);
  info.modelHash = "fnv1a64:0000000000000001";
  writeStaticInfo(dir.file("m.dsi"), info);
  CHECK(isStaticInfoFile(dir.file("m.dsi")));
  CHECK_NOTHROW(readStaticInfo(dir.file("m.dsi"), std::string("fnv1a64:0000000000000001")));
  CHECK_THROWS_WITH_AS(readStaticInfo(dir.file("m.dsi"), std::string("fnv1a64:0000000000000002")),
                       doctest::Contains("stale"), InputError);
}

TEST_CASE("a failed write leaves the previous file as it was") {
  TempDir dir;
  std::mt19937_64 rng(12);
  StaticInfo good = testing::randomStaticInfo(rng, 5);
  const std::string path = dir.file("m.dsi");
  writeStaticInfo(path, good);
  const std::string before = store::readWholeFile(path, 1 << 30);

  StaticInfo bad = good;
  bad.partNames.push_back("extra");  // per-part lists disagree
  CHECK_THROWS_WITH_AS(writeStaticInfo(path, bad), doctest::Contains("refusing to write"), Error);
  CHECK(store::readWholeFile(path, 1 << 30) == before);
  CHECK_THROWS_AS(writeStaticInfo(dir.file("no/such/dir/m.dsi"), good), Error);
  CHECK(dir.entries() == 1);
}

TEST_CASE("validation catches what the planner would trip over") {
  std::mt19937_64 rng(13);
  StaticInfo info;
  do info = testing::randomStaticInfo(rng, 6);
  while (info.partNames.size() < 3 || info.fixed[0]);
  CHECK(validateStaticInfo(info).empty());
  auto withBlockers = [&](std::vector<SingularBlocker> blockers) {
    StaticInfo x = info;
    x.actions[0].singular.push_back({Vec3::UnitX(), std::move(blockers)});
    return validateStaticInfo(x);
  };
  CHECK(withBlockers({{1, 1}, {2, 1}}).empty());
  CHECK_FALSE(withBlockers({{2, 1}, {1, 1}}).empty());                    // not ascending
  CHECK_FALSE(withBlockers({{0, 1}}).empty());                            // blocks itself
  CHECK_FALSE(withBlockers({{1, 0}}).empty());                            // empty mask stored
  CHECK_FALSE(withBlockers({{1, ~fullMask(info.params.res)}}).empty());   // bits beyond res² (res <= 7)
  CHECK_FALSE(withBlockers({{99, 1}}).empty());                           // no such part
  StaticInfo x = info;
  x.actions[0].dual.push_back({Vec3::UnitX(), Vec3::UnitY(), {}, {{1, {{3, 5}, {5, 6}}}}});
  CHECK_FALSE(validateStaticInfo(x).empty());  // overlapping stop ranges
  x.actions[0].dual.back().secondaryBlockers[0].stops = {{3, 5}, {6, info.params.stops}};
  CHECK_FALSE(validateStaticInfo(x).empty());  // beyond the last stop
}

TEST_CASE("model content hash is FNV-1a 64 of the file bytes") {
  TempDir dir;
  writeBytes(dir.file("a.obj"), "a");
  CHECK(store::modelContentHash(dir.file("a.obj")) == "fnv1a64:af63dc4c8601ec8c");  // published FNV-1a 64 of "a"
  writeBytes(dir.file("e.obj"), "");
  CHECK(store::modelContentHash(dir.file("e.obj")) == "fnv1a64:cbf29ce484222325");
  CHECK_THROWS_AS(store::modelContentHash(dir.file("none.obj")), InputError);
}

TEST_CASE("checkStaticInfoMatches compares part names and groups with the model") {
  Assembly as;
  as.file = "m.obj";
  as.groups.resize(1);
  as.parts.resize(2);
  as.parts[0].name = "a";
  as.parts[1] = Part{1, "b", 0};
  StaticInfo info;
  info.partNames = {"a", "b"};
  info.partGroups = {0, 0};
  info.shrunkShapes.resize(1);
  CHECK_NOTHROW(checkStaticInfoMatches(info, as, "m.dsi"));
  info.partNames[1] = "c";
  CHECK_THROWS_WITH_AS(checkStaticInfoMatches(info, as, "m.dsi"), doctest::Contains("m.dsi: part 1 is 'c'"), InputError);
  info.partNames.pop_back();
  CHECK_THROWS_AS(checkStaticInfoMatches(info, as, "m.dsi"), InputError);
}
