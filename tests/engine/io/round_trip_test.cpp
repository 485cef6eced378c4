// The same assembly written as .iv, .obj, .gltf and .glb loads back to the same parts: names,
// part groups (as a partition of the parts) and world geometry within the format's precision.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "engine/core/error.h"
#include "engine/io/load.h"
#include "engine/io/obj_reader.h"
#include "engine/io/obj_writer.h"
#include "engine/io/save.h"

using namespace dismantle;
namespace fs = std::filesystem;

namespace {

Mesh box(double sx, double sy, double sz) {
  Mesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(sx * (i & 1), sy * ((i >> 1) & 1), sz * ((i >> 2) & 1));
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// Instances by translation, a rotated instance, a scaled one, awkward names, far-away parts.
Assembly awkwardAssembly() {
  std::vector<RawPart> raw;
  const Mat3 rot = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  raw.push_back({"bolt", box(1, 1, 3), Mat3::Identity(), Vec3(0, 0, 0)});
  raw.push_back({"bolt", box(1, 1, 3), Mat3::Identity(), Vec3(5, 0, 0)});
  raw.push_back({"bolt \"quoted\" \\ name", box(1, 1, 3), rot, Vec3(0, 7, 0)});
  raw.push_back({"bolt#2", box(1, 1, 3), rot, Vec3(1e4 + 0.123456789, 7, 0)});
  raw.push_back({"plate with spaces", box(10, 10, 0.5), Mat3::Identity() * 2.0, Vec3(-3, -3, -1)});
  raw.push_back({"", box(0.25, 0.5, 0.75).translated(Vec3(3, 3, 3)), Mat3::Identity(), Vec3::Zero()});
  return buildAssembly(raw, "memory", "memory");
}

bool sameGroup(const Assembly& a, int i, int j) { return a.parts[i].group == a.parts[j].group; }

void checkSameParts(const Assembly& a, const Assembly& b, double tol) {
  REQUIRE(a.parts.size() == b.parts.size());
  CHECK(a.groups.size() == b.groups.size());
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    CAPTURE(i);
    CHECK(a.parts[i].name == b.parts[i].name);
    for (std::size_t j = 0; j < i; ++j) CHECK(sameGroup(a, int(i), int(j)) == sameGroup(b, int(i), int(j)));
    const Mesh wa = a.worldMesh(int(i)), wb = b.worldMesh(int(i));
    REQUIRE(wa.triangleCount() == wb.triangleCount());
    double err = 0;
    for (std::size_t t = 0; t < wa.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) err = std::max(err, (wa.vertices[wa.triangles[t][k]] - wb.vertices[wb.triangles[t][k]]).norm());
    CHECK(err <= tol);
  }
}

fs::path tempDir() {
  fs::path d = fs::temp_directory_path() / ("dismantle_round_trip_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void roundTrip(const Assembly& a, const std::string& label) {
  const fs::path dir = tempDir();
  for (const std::string ext : {".obj", ".iv", ".gltf", ".glb"}) {
    CAPTURE(label);
    CAPTURE(ext);
    const std::string path = (dir / ("rt" + ext)).string();
    saveAssembly(a, path);
    const Assembly b = loadAssembly(path);
    // OBJ is written with %.17g (exact); .iv and glTF store floats of the centred meshes.
    const double tol = ext == ".obj" ? 1e-9 * a.diameter : 1e-6 * a.diameter;
    checkSameParts(a, b, tol);
  }
  fs::remove_all(dir);
}

}  // namespace

TEST_CASE("round trip through .obj, .iv, .gltf and .glb keeps names, groups and geometry") {
  const Assembly a = awkwardAssembly();
  REQUIRE(a.parts.size() == 6);
  CHECK(a.groups.size() == 4);  // bolts by translation, rotated bolts, plate, small box
  roundTrip(a, "awkward");
}

TEST_CASE("round trip of the real models") {
  const std::string data = DISMANTLE_TEST_DATA;
  for (const char* m : {"/iv_vise/vise.iv", "/step_as1-oc-214/derived/as1-oc-214.glb", "/gltf_2CylinderEngine/2CylinderEngine.gltf"})
    roundTrip(loadAssembly(data + m), m);
}

TEST_CASE("OBJ write then parse gives back the written coordinates bit for bit") {
  const Assembly a = awkwardAssembly();
  std::ostringstream out;
  writeObj(out, a);
  const auto raw = parseObj(out.str(), "rt.obj", {});
  REQUIRE(raw.size() == a.parts.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const Mesh w = a.worldMesh(int(i));
    // The reader numbers vertices by first use: compare corner by corner.
    REQUIRE(raw[i].mesh.triangleCount() == w.triangleCount());
    CHECK(raw[i].mesh.vertices.size() == w.vertices.size());
    for (std::size_t t = 0; t < w.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) CHECK(raw[i].mesh.vertices[raw[i].mesh.triangles[t][k]] == w.vertices[w.triangles[t][k]]);
  }
}

TEST_CASE("saving is atomic: a failed save leaves the old file alone") {
  const fs::path dir = tempDir();
  const std::string path = (dir / "keep.obj").string();
  const Assembly a = awkwardAssembly();
  saveAssembly(a, path);
  const auto before = fs::file_size(path);
  CHECK_THROWS_AS(saveAssembly(a, (dir / "keep.stl").string()), Error);
  CHECK(fs::file_size(path) == before);
  // The rename fails (the target is a non-empty folder): the error names it, nothing is left over.
  const fs::path blocker = dir / "blocked.obj";
  fs::create_directories(blocker / "inside");
  CHECK_THROWS_WITH_AS(saveAssembly(a, blocker.string()), doctest::Contains("blocked.obj"), Error);
  CHECK(fs::is_directory(blocker / "inside"));
  for (const auto& e : fs::directory_iterator(dir))  // the temporary file is removed
    CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
  fs::remove_all(dir);
}
