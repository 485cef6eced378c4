// `dismantle info`: the JSON shape of SPEC §6, and bad input (SPEC §8): every kind of broken file
// gives one clear line naming the file and the problem, a non-zero exit and no crash.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <limits>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "preprocess_cli_util.h"

using namespace dismantle::preprocess_cli;

namespace {

std::string data(const std::string& rel) { return std::string(DISMANTLE_TEST_DATA) + "/" + rel; }

std::string base64(const std::string& bytes) {
  static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    unsigned v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out.push_back(k <= n ? a[(v >> (18 - 6 * k)) & 63] : '=');
  }
  return out;
}

// A glTF with one triangle mesh (positions given), embedded buffer; `tweak` edits the JSON.
std::string gltfText(const std::vector<float>& xyz, const std::function<void(nlohmann::json&)>& tweak = {}) {
  std::string bin(xyz.size() * 4, '\0');
  std::memcpy(bin.data(), xyz.data(), bin.size());
  nlohmann::json j = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"name", "tri"}, {"mesh", 0}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"mode", 4}}}}}}},
      {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", xyz.size() / 3}, {"type", "VEC3"}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", bin.size()}}}},
      {"buffers", {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}}}};
  if (tweak) tweak(j);
  return j.dump();
}

std::string randomBytes(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::string s(n, '\0');
  for (char& c : s) c = static_cast<char>(rng() & 0xff);
  return s;
}

// The error line names the file and says `problem`; exit code 1; nothing on stdout.
void expectClearError(const std::string& path, const std::string& problem) {
  CAPTURE(path);
  const RunResult r = runDismantle("info " + quote(path));
  CAPTURE(r.err);
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("dismantle: " + path + ": ") == 0);
  CHECK(r.err.find(problem) != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.out.empty());
}

}  // namespace

TEST_CASE("info --json has SPEC §6's shape") {
  const std::string file = data("step_as1-oc-214/derived/as1-oc-214.glb");
  const RunResult r = runDismantle("info " + quote(file) + " --json");
  REQUIRE(r.exitCode == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"file", "format", "parts", "groups", "meshes", "triangles", "bbox", "warnings"}) {
    CAPTURE(key);
    CHECK(j.contains(key));
  }
  CHECK(j["file"] == file);
  CHECK(j["format"] == "glb");
  CHECK(j["groups"] == 9);
  CHECK(j["meshes"] == 5);
  CHECK(j["triangles"] == 6472);
  CHECK(j["warnings"].is_array());
  REQUIRE(j["bbox"].is_array());
  REQUIRE(j["bbox"].size() == 2);
  CHECK(j["bbox"][0].size() == 3);
  REQUIRE(j["parts"].size() == 18);
  std::size_t triangles = 0;
  for (std::size_t i = 0; i < j["parts"].size(); ++i) {
    const auto& p = j["parts"][i];
    for (const char* key : {"index", "name", "group", "triangles", "bbox"}) CHECK(p.contains(key));
    CHECK(p["index"] == i);
    CHECK(p["name"].is_string());
    CHECK(p["group"].is_number_integer());
    CHECK(p["bbox"].size() == 2);
    CHECK(p["bbox"][1].size() == 3);
    triangles += p["triangles"].get<std::size_t>();
  }
  CHECK(triangles == 6472);
  CHECK(j["parts"][0]["name"] == "nut_1");
}

TEST_CASE("info --part-level picks the scene-graph level of parts") {
  const std::string iv = quote(data("iv_simpleEngine/simpleEngine.iv"));
  auto parts = [&](const std::string& level) {
    const RunResult r = runDismantle("info " + iv + " --json --part-level " + level);
    REQUIRE(r.exitCode == 0);
    return nlohmann::json::parse(r.out)["parts"].size();
  };
  CHECK(parts("auto") == 10);
  CHECK(parts("top") == 10);
  CHECK(parts("shape") == 23);
  const RunResult bad = runDismantle("info " + iv + " --part-level leaf");
  CHECK(bad.exitCode == 2);
  CHECK(bad.err.find("--part-level must be") != std::string::npos);
}

TEST_CASE("missing, empty and directory inputs") {
  ScratchDir dir;
  expectClearError(dir.file("nothing.obj"), "no such file");
  writeFile(dir.file("empty.obj"), "");
  expectClearError(dir.file("empty.obj"), "file is empty");
  writeFile(dir.file("empty.glb"), "");
  expectClearError(dir.file("empty.glb"), "file is empty");
  std::filesystem::create_directories(dir.path / "folder.iv");
  expectClearError(dir.file("folder.iv"), "is a directory");
  writeFile(dir.file("model.stl"), "solid x\nendsolid x\n");
  expectClearError(dir.file("model.stl"), "unsupported file type '.stl'");
}

TEST_CASE("truncated files") {
  ScratchDir dir;
  const std::string glb = readFile(data("step_as1-oc-214/derived/as1-oc-214.glb"));
  writeFile(dir.file("cut.glb"), glb.substr(0, glb.size() / 2));
  expectClearError(dir.file("cut.glb"), "not a readable GLB file");
  writeFile(dir.file("header.glb"), glb.substr(0, 10));
  expectClearError(dir.file("header.glb"), "not a readable GLB file");
  const std::string gltf = gltfText({0, 0, 0, 1, 0, 0, 0, 1, 0});
  writeFile(dir.file("cut.gltf"), gltf.substr(0, gltf.size() / 2));
  expectClearError(dir.file("cut.gltf"), "not a readable glTF file");
  const std::string iv = readFile(data("iv_simpleEngine/simpleEngine.iv"));
  writeFile(dir.file("cut.iv"), iv.substr(0, iv.size() / 2));
  expectClearError(dir.file("cut.iv"), "not a readable Open Inventor / VRML file");
  writeFile(dir.file("cut_ascii.iv"), "#Inventor V2.1 ascii\nSeparator { Coordinate3 { point [ 0 0 0, 1 0");
  expectClearError(dir.file("cut_ascii.iv"), "not a readable Open Inventor / VRML file");
  writeFile(dir.file("cut.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2");
  expectClearError(dir.file("cut.obj"), "line 4: a face needs at least 3 vertices");
  // An external buffer shorter than the JSON says.
  const std::string bin(36, '\0');
  writeFile(dir.file("short.bin"), bin.substr(0, 20));
  writeFile(dir.file("short.gltf"), gltfText({0, 0, 0, 1, 0, 0, 0, 1, 0}, [](nlohmann::json& j) { j["buffers"][0]["uri"] = "short.bin"; }));
  expectClearError(dir.file("short.gltf"), "not a readable glTF file");
}

TEST_CASE("garbage and wrong extensions") {
  ScratchDir dir;
  for (const char* ext : {".obj", ".gltf", ".glb", ".iv", ".wrl"}) {
    const std::string path = dir.file(std::string("noise") + ext);
    writeFile(path, randomBytes(5000, 7));
    expectClearError(path, "but the content is binary data");
  }
  writeFile(dir.file("text.gltf"), "this is not json\n");
  expectClearError(dir.file("text.gltf"), "the extension '.gltf' says glTF, but the content is plain text");
  writeFile(dir.file("bad.gltf"), "{ \"asset\": { \"version\": \"2.0\" }, \"nodes\": [ { \"mesh\": 0 ");
  expectClearError(dir.file("bad.gltf"), "not a readable glTF file");
  writeFile(dir.file("words.obj"), "Lorem ipsum dolor sit amet,\nconsectetur adipiscing elit\n");
  expectClearError(dir.file("words.obj"), "does not look like an OBJ file (line 1: unknown statement 'Lorem')");
  // Right content, wrong extension.
  const std::string obj = "o a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  writeFile(dir.file("obj_as.glb"), obj);
  expectClearError(dir.file("obj_as.glb"), "the extension '.glb' says glTF, but the content is plain text (OBJ?)");
  writeFile(dir.file("glb_as.obj"), readFile(data("step_as1-oc-214/derived/as1-oc-214.glb")));
  expectClearError(dir.file("glb_as.obj"), "the extension '.obj' says OBJ (text), but the content is binary glTF (GLB)");
  writeFile(dir.file("iv_as.gltf"), readFile(data("iv_vise/derived/vise_ascii.iv")));
  expectClearError(dir.file("iv_as.gltf"), "but the content is Open Inventor");
  writeFile(dir.file("obj_as.iv"), obj);
  expectClearError(dir.file("obj_as.iv"), "the extension '.iv' says Open Inventor / VRML, but the content is plain text");
  // Inside one family the content decides, with a warning.
  writeFile(dir.file("json_as.glb"), gltfText({0, 0, 0, 1, 0, 0, 0, 1, 0}));
  const RunResult r = runDismantle("info " + quote(dir.file("json_as.glb")) + " --json");
  CHECK(r.exitCode == 0);
  CHECK(r.out.find("the extension is '.glb' but the content is JSON") != std::string::npos);
}

TEST_CASE("NaN and infinite coordinates") {
  ScratchDir dir;
  writeFile(dir.file("nan.obj"), "o a\nv 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
  expectClearError(dir.file("nan.obj"), "line 3: vertex has a non-finite coordinate (nan)");
  writeFile(dir.file("inf.obj"), "o a\nv 0 0 0\nv 1 0 -inf\nv 0 1 0\nf 1 2 3\n");
  expectClearError(dir.file("inf.obj"), "line 3: vertex has a non-finite coordinate");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  writeFile(dir.file("nan.gltf"), gltfText({0, 0, 0, 1, nan, 0, 0, 1, 0}));
  expectClearError(dir.file("nan.gltf"), "part 'tri': vertex 1 has a non-finite coordinate");
  std::string overflow = gltfText({0, 0, 0, 1, 0, 0, 0, 1, 0}, [](nlohmann::json& j) {
    j["nodes"][0]["translation"] = {1, 2, 12345.5};
  });
  overflow.replace(overflow.find("12345.5"), 7, "1e400");  // overflows a double: not finite
  writeFile(dir.file("nanmatrix.gltf"), overflow);
  const RunResult r = runDismantle("info " + quote(dir.file("nanmatrix.gltf")));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find(dir.file("nanmatrix.gltf")) != std::string::npos);
  writeFile(dir.file("nan.iv"), "#Inventor V2.1 ascii\nSeparator { Coordinate3 { point [ 0 0 0, 1 0 nan, 0 1 0 ] } FaceSet { numVertices 3 } }\n");
  expectClearError(dir.file("nan.iv"), "Couldn't read value for field \"point\" of Coordinate3");
}

TEST_CASE("degenerate triangles: dropped with a warning, an error when nothing is left") {
  ScratchDir dir;
  writeFile(dir.file("flat.obj"), "o flat\nv 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n");
  expectClearError(dir.file("flat.obj"), "no part with triangles found");
  writeFile(dir.file("some.obj"), "o ok\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\nf 1 1 2\n");
  const RunResult r = runDismantle("info " + quote(dir.file("some.obj")));
  CHECK(r.exitCode == 0);
  CHECK(r.out.find("warning: dropped 1 degenerate triangle(s) in 1 part(s): 'ok' (1)") != std::string::npos);
  writeFile(dir.file("flat.gltf"), gltfText({0, 0, 0, 1, 1, 1, 2, 2, 2}));
  expectClearError(dir.file("flat.gltf"), "no part with triangles found");
}

TEST_CASE("huge counts are refused before memory is allocated") {
  ScratchDir dir;
  // An accessor claiming four billion vertices in a 36-byte buffer.
  writeFile(dir.file("claims.gltf"), gltfText({0, 0, 0, 1, 0, 0, 0, 1, 0}, [](nlohmann::json& j) {
              j["accessors"][0]["count"] = 4000000000u;
            }));
  expectClearError(dir.file("claims.gltf"), "exceed the limit");
  writeFile(dir.file("claims_small.gltf"), gltfText({0, 0, 0, 1, 0, 0, 0, 1, 0}, [](nlohmann::json& j) {
              j["accessors"][0]["count"] = 1000;
            }));
  expectClearError(dir.file("claims_small.gltf"), "claims 1000 elements, but its buffer view holds only 36 bytes");
  // A 40-node tree where each node has the next one as its child twice: 2^40 instances.
  writeFile(dir.file("explode.gltf"), gltfText({0, 0, 0, 1, 0, 0, 0, 1, 0}, [](nlohmann::json& j) {
              nlohmann::json nodes = nlohmann::json::array();
              for (int i = 0; i < 40; ++i) nodes.push_back({{"mesh", 0}, {"children", {i + 1, i + 1}}});
              nodes.push_back({{"mesh", 0}});
              j["nodes"] = nodes;
            }));
  expectClearError(dir.file("explode.gltf"), "mesh instances exceed the limit of 200000 parts");
  // A cycle in the node hierarchy.
  writeFile(dir.file("cycle.gltf"), gltfText({0, 0, 0, 1, 0, 0, 0, 1, 0}, [](nlohmann::json& j) {
              j["nodes"] = {{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}};
            }));
  expectClearError(dir.file("cycle.gltf"), "a cycle in the node hierarchy");
  // 250,000 one-triangle parts in an OBJ (a 5 MB file): over the part limit.
  std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  obj.reserve(6'000'000);
  for (int i = 0; i < 250000; ++i) obj += "o p" + std::to_string(i) + "\nf 1 2 3\n";
  writeFile(dir.file("many.obj"), obj);
  expectClearError(dir.file("many.obj"), "250000 parts exceed the limit of 200000");
}

TEST_CASE("an index past the end of the vertices") {
  ScratchDir dir;
  writeFile(dir.file("idx.gltf"), gltfText({0, 0, 0, 1, 0, 0, 0, 1, 0}, [](nlohmann::json& j) {
              // indices accessor over the same bytes read as unsigned ints (huge values)
              j["accessors"].push_back({{"bufferView", 0}, {"componentType", 5125}, {"count", 3}, {"type", "SCALAR"}});
              j["accessors"][1]["byteOffset"] = 12;
              j["meshes"][0]["primitives"][0]["indices"] = 1;
            }));
  expectClearError(dir.file("idx.gltf"), "is out of range (3 vertices)");
}
