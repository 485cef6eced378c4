#include <doctest/doctest.h>

#include "engine/assembly/assembly.h"
#include "engine/core/error.h"

using namespace dismantle;

namespace {

Mesh unitCube() {
  Mesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

}  // namespace

TEST_CASE("identical meshes baked at different places form one group and names become unique") {
  std::vector<RawPart> raw(3);
  raw[0] = {"cube", unitCube(), Mat3::Identity(), Vec3::Zero()};
  raw[1] = {"cube", unitCube().translated(Vec3(5, 0, 0)), Mat3::Identity(), Vec3::Zero()};
  Mat3 rot;
  rot << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  raw[2] = {"cube", unitCube(), rot, Vec3(0, 5, 0)};
  Assembly as = buildAssembly(raw, "mem", "memory");
  REQUIRE(as.parts.size() == 3);
  CHECK(as.parts[0].name == "cube");
  CHECK(as.parts[1].name == "cube#2");
  CHECK(as.parts[2].name == "cube#3");
  CHECK(as.groups.size() == 2);  // the rotated one is its own group
  CHECK(as.meshes.size() == 1);  // but shares the base mesh
  CHECK(as.parts[0].group == as.parts[1].group);
  CHECK((as.worldMesh(1).bbox().lo - Vec3(5, 0, 0)).norm() < 1e-12);
  CHECK(as.groups[as.parts[2].group].axesFromFile);
  CHECK(as.diameter == doctest::Approx(std::sqrt(7.0 * 7.0 + 6.0 * 6.0 + 1.0)));  // x in [-1, 6] (the rotated cube), y in [0, 6]
}

TEST_CASE("invalid meshes are refused with the file name") {
  std::vector<RawPart> raw(1);
  raw[0].name = "bad";
  raw[0].mesh = unitCube();
  raw[0].mesh.vertices[3].x() = std::nan("");
  CHECK_THROWS_WITH_AS(buildAssembly(raw, "x.obj", "obj"), doctest::Contains("x.obj: part 'bad'"), InputError);
}
