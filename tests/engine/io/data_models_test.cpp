// Every model in tests/data loads with the part, group and mesh counts derived from the files
// themselves (tests/data/README.md, engine/io/README.md say how each expectation was derived).
#include <doctest/doctest.h>

#include <cmath>
#include <set>

#include "engine/io/gltf_reader.h"
#include "engine/io/inventor_reader.h"
#include "engine/io/load.h"

using namespace dismantle;

namespace {

std::string data(const std::string& rel) { return std::string(DISMANTLE_TEST_DATA) + "/" + rel; }

struct Counts {
  std::size_t parts, groups, meshes, triangles;
};

void checkCounts(const Assembly& as, Counts c) {
  CHECK(as.parts.size() == c.parts);
  CHECK(as.groups.size() == c.groups);
  CHECK(as.meshes.size() == c.meshes);
  CHECK(as.triangleCount() == c.triangles);
  // Stable indices in file order, unique names, every part in exactly one group.
  std::set<std::string> names;
  std::size_t members = 0;
  for (std::size_t i = 0; i < as.parts.size(); ++i) {
    CHECK(as.parts[i].index == static_cast<int>(i));
    names.insert(as.parts[i].name);
  }
  for (const PartGroup& g : as.groups) members += g.members.size();
  CHECK(names.size() == as.parts.size());
  CHECK(members == as.parts.size());
}

std::size_t rawTriangles(const std::vector<RawPart>& raw) {
  std::size_t n = 0;
  for (const RawPart& p : raw) n += p.mesh.triangleCount();
  return n;
}

}  // namespace

TEST_CASE("iv_simpleEngine (binary Open Inventor): 10 top-level parts of 23 shapes, 1,140 triangles") {
  const Assembly as = loadAssembly(data("iv_simpleEngine/simpleEngine.iv"));
  CHECK(as.format == "iv");
  // Two pairs of equal cubes differ only by translation (parts 4/6 and 5/7): 10 parts, 8 groups.
  checkCounts(as, {10, 8, 8, 1140});
  CHECK(as.parts[4].group == as.parts[6].group);
  CHECK(as.parts[5].group == as.parts[7].group);
  LoadOptions shapes;
  shapes.partLevel = LoadOptions::PartLevel::Shape;
  const Assembly perShape = loadAssembly(data("iv_simpleEngine/simpleEngine.iv"), shapes);
  CHECK(perShape.parts.size() == 23);  // Cube 6, Cylinder 9, QuadMesh 8 (SOURCE.txt)
  CHECK(perShape.triangleCount() == 1140);
}

TEST_CASE("binary and ASCII Open Inventor of the same model load to the same parts") {
  for (const char* m : {"iv_simpleEngine/simpleEngine", "iv_vise/vise"}) {
    CAPTURE(m);
    const std::string base = m;
    const std::string stem = base.substr(base.find('/') + 1);
    const Assembly bin = loadAssembly(data(base + ".iv"));
    const Assembly asc = loadAssembly(data(base.substr(0, base.find('/')) + "/derived/" + stem + "_ascii.iv"));
    REQUIRE(bin.parts.size() == asc.parts.size());
    CHECK(bin.groups.size() == asc.groups.size());
    for (std::size_t i = 0; i < bin.parts.size(); ++i) {
      const Mesh a = bin.worldMesh(static_cast<int>(i)), b = asc.worldMesh(static_cast<int>(i));
      REQUIRE(a.vertices.size() == b.vertices.size());
      double err = 0;
      for (std::size_t k = 0; k < a.vertices.size(); ++k) err = std::max(err, (a.vertices[k] - b.vertices[k]).norm());
      CHECK(err < 1e-6);
    }
  }
}

TEST_CASE("iv_vise (binary Open Inventor): 7 top-level parts of 31 shapes") {
  const Assembly as = loadAssembly(data("iv_vise/vise.iv"));
  // 1,642 triangles from Coin, of which 8 FaceSet slivers have zero area and are dropped.
  checkCounts(as, {7, 7, 7, 1634});
  CHECK(as.warnings.size() == 1);
  LoadOptions shapes;
  shapes.partLevel = LoadOptions::PartLevel::Shape;
  std::vector<std::string> warnings;
  const auto raw = readInventorParts(data("iv_vise/vise.iv"), shapes, &warnings);
  CHECK(raw.size() == 31);  // Cube 10, Cylinder 2, FaceSet 12, QuadMesh 4, Sphere 3
  CHECK(rawTriangles(raw) == 1642);
}

TEST_CASE("gltf_2CylinderEngine: 67 mesh-node instances of 29 meshes, repeats found") {
  std::vector<std::string> warnings;
  const auto raw = readGltfParts(data("gltf_2CylinderEngine/2CylinderEngine.gltf"), {}, &warnings);
  CHECK(raw.size() == 67);
  CHECK(rawTriangles(raw) == 121496);
  const Assembly as = loadAssembly(data("gltf_2CylinderEngine/2CylinderEngine.gltf"));
  // 45 = distinct (mesh, world rotation) pairs, computed independently from the JSON node tree;
  // 11,160 triangles are degenerate (repeated indices / zero area) and dropped.
  checkCounts(as, {67, 45, 29, 110336});
  std::size_t repeated = 0;
  for (const PartGroup& g : as.groups) repeated += g.members.size() > 1;
  CHECK(repeated == 9);  // groups of 5,5,5,5,3,2,2,2,2
  LoadOptions top;
  top.partLevel = LoadOptions::PartLevel::TopLevel;
  CHECK(loadAssembly(data("gltf_2CylinderEngine/2CylinderEngine.gltf"), top).parts.size() == 13);  // sub-assemblies
}

TEST_CASE("step_as1-oc-214 GLB: 18 parts, 5 distinct designs, 9 part groups") {
  const Assembly as = loadAssembly(data("step_as1-oc-214/derived/as1-oc-214.glb"));
  CHECK(as.format == "glb");
  // Each instance has its own mesh copy in the GLB; geometry identity finds the 5 products
  // (nut, rod, bolt, l-bracket, plate); 9 = distinct (product, world rotation) pairs.
  checkCounts(as, {18, 9, 5, 6472});
  CHECK(as.parts[0].name == "nut_1");
  CHECK(as.diameter == doctest::Approx(0.263735).epsilon(1e-5));  // parts.json bbox_diag (in metres here)
  // The baked world-coordinate OBJ of the same model (6 significant digits) groups the same way.
  const Assembly obj = loadAssembly(data("step_as1-oc-214/derived/as1-oc-214.obj"));
  CHECK(obj.parts.size() == 18);
  CHECK(obj.groups.size() == 9);
}

TEST_CASE("obj_asap_beam_assembly: 5 parts from the assembled GLB and from OBJs placed by config.json") {
  const Assembly glb = loadAssembly(data("obj_asap_beam_assembly/derived/beam_assembly_from_viz_data.glb"));
  const Assembly placed = loadAssembly(data("obj_asap_beam_assembly/config.json"));
  // The "two pairs of identical parts" are not identical meshes: 0/1 differ in 203 vertices by up
  // to 3.3e-3, and 3 is 2 turned by 180° in its local frame. So 5 groups, 5 meshes.
  checkCounts(glb, {5, 5, 5, 48422});
  checkCounts(placed, {5, 5, 5, 48422});
  // The same world geometry both ways (GLB stores floats baked in world coordinates).
  for (std::size_t i = 0; i < 5; ++i) {
    CAPTURE(i);
    const Mesh a = glb.worldMesh(static_cast<int>(i)), b = placed.worldMesh(static_cast<int>(i));
    CHECK(a.vertices.size() == b.vertices.size());
    CHECK(a.triangleCount() == b.triangleCount());
    // The GLB reorders vertices: compare as point sets (each point's nearest counterpart).
    double err = 0;
    for (const Vec3& p : a.vertices) {
      double best = 1e300;
      for (const Vec3& q : b.vertices) best = std::min(best, (p - q).squaredNorm());
      err = std::max(err, std::sqrt(best));
    }
    CHECK(err < 1e-5 * glb.diameter);
  }
}

TEST_CASE("brep_mal_nut_rod_screw derived OBJ: 3 parts") {
  const Assembly as = loadAssembly(data("brep_mal_nut_rod_screw/derived/mal_assembly.obj"));
  checkCounts(as, {3, 3, 3, 2016});
}
