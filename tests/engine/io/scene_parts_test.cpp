// Which scene-graph level becomes a part, and the frame each part keeps (engine/io/README.md).
#include <doctest/doctest.h>

#include <Eigen/Geometry>

#include "engine/io/scene_parts.h"

using namespace dismantle;

namespace {

std::shared_ptr<const Mesh> triangle(double s) {
  auto m = std::make_shared<Mesh>();
  m->vertices = {Vec3(0, 0, 0), Vec3(s, 0, 0), Vec3(0, s, 0)};
  m->triangles = {{0, 1, 2}};
  return m;
}

Eigen::Matrix4d placement(const Mat3& R, const Vec3& t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = R;
  m.topRightCorner<3, 1>() = t;
  return m;
}

ShapeOccurrence shape(std::vector<SceneStep> path, Eigen::Matrix4d model = Eigen::Matrix4d::Identity(), double s = 1) {
  path.back().isShape = true;
  return {std::move(path), model, triangle(s), "fallback", 0};
}

// root wrapper "asm" (the only top-level node) > {"left" > {unnamed group > 2 shapes}, unnamed > shape, named shape}
std::vector<ShapeOccurrence> scene() {
  return {shape({{0, "asm"}, {0, "left"}, {0, ""}, {0, "bolt"}}),
          shape({{0, "asm"}, {0, "left"}, {0, ""}, {1, ""}}),
          shape({{0, "asm"}, {1, ""}, {0, ""}}),
          shape({{0, "asm"}, {2, "washer"}}),
          shape({{0, "asm"}, {3, ""}, {0, "sub"}, {0, ""}})};
}

std::vector<std::string> names(const std::vector<RawPart>& parts) {
  std::vector<std::string> n;
  for (const RawPart& p : parts) n.push_back(p.name);
  return n;
}

}  // namespace

TEST_CASE("TopLevel: children of the deepest node common to all shapes") {
  const auto parts = partsFromOccurrences(scene(), PartRule::TopLevel);
  // The single-child wrapper "asm" is skipped: its children are the parts.
  CHECK(names(parts) == std::vector<std::string>{"left", "fallback", "washer", "fallback"});
  CHECK(parts[0].mesh.triangleCount() == 2);
}

TEST_CASE("NearestNamedGroup (Auto for Inventor): the nearest named group below the common node") {
  const auto parts = partsFromOccurrences(scene(), PartRule::NearestNamedGroup);
  // "bolt" is a shape, so it does not count; "washer" is a shape directly at top level (its own
  // top-level part, keeping its name); "sub" is a named group deeper down.
  CHECK(names(parts) == std::vector<std::string>{"left", "fallback", "washer", "sub"});
}

TEST_CASE("NearestNamedNode counts named shapes too and EachShape makes every occurrence a part") {
  CHECK(names(partsFromOccurrences(scene(), PartRule::NearestNamedNode)) ==
        std::vector<std::string>{"bolt", "left", "fallback", "washer", "sub"});
  const auto each = partsFromOccurrences(scene(), PartRule::EachShape);
  CHECK(each.size() == 5);
  // The same node reached along two paths (instancing) is two parts.
  std::vector<ShapeOccurrence> twice = {shape({{0, "a"}, {0, "s"}}), shape({{1, "a"}, {0, "s"}})};
  CHECK(partsFromOccurrences(twice, PartRule::EachShape).size() == 2);
  CHECK(partsFromOccurrences(twice, PartRule::TopLevel).size() == 2);
}

TEST_CASE("a part keeps its first shape placement as its frame and expresses other shapes in it") {
  const Mat3 R1 = Eigen::AngleAxisd(0.7, Vec3(0, 0, 1)).toRotationMatrix() * 2.0;
  const Mat3 R2 = Eigen::AngleAxisd(-0.2, Vec3(1, 1, 0).normalized()).toRotationMatrix();
  const Vec3 t1(1, 2, 3), t2(-4, 5, 0.5);
  std::vector<ShapeOccurrence> occ = {shape({{0, "p"}, {0, ""}}, placement(R1, t1)),
                                      shape({{0, "p"}, {1, ""}}, placement(R2, t2), 3.0),
                                      shape({{1, "q"}, {0, ""}})};
  const auto parts = partsFromOccurrences(occ, PartRule::TopLevel);
  REQUIRE(parts.size() == 2);
  const RawPart& p = parts[0];
  CHECK((p.R - R1).norm() == 0.0);
  CHECK((p.t - t1).norm() == 0.0);
  CHECK(p.mesh.vertices[0] == Vec3(0, 0, 0));  // the first shape untouched (no arithmetic)
  CHECK(p.precision >= 1e-6);                  // the re-expressed one went through matrices
  // World positions of the second shape are preserved.
  for (int k = 0; k < 3; ++k) {
    const Vec3 world = p.R * p.mesh.vertices[3 + k] + p.t;
    const Vec3 expected = R2 * occ[1].mesh->vertices[k] + t2;
    CHECK((world - expected).norm() < 1e-12);
  }
}

TEST_CASE("equal instances under equal rotations get identical local meshes") {
  const Mat3 R = Eigen::AngleAxisd(0.3, Vec3(0, 1, 0)).toRotationMatrix();
  std::vector<ShapeOccurrence> occ = {shape({{0, "a"}, {0, ""}}, placement(R, Vec3(0, 0, 0))),
                                      shape({{1, "b"}, {0, ""}}, placement(R, Vec3(9, 0, 0)))};
  const auto parts = partsFromOccurrences(occ, PartRule::TopLevel);
  REQUIRE(parts.size() == 2);
  CHECK(parts[0].mesh.vertices == parts[1].mesh.vertices);
  CHECK(parts[0].R == parts[1].R);
}

TEST_CASE("a singular first placement is not used as a frame") {
  std::vector<ShapeOccurrence> occ = {shape({{0, "flat"}}, placement(Mat3::Zero(), Vec3(1, 1, 1)))};
  const auto parts = partsFromOccurrences(occ, PartRule::EachShape);
  REQUIRE(parts.size() == 1);
  CHECK(parts[0].R == Mat3::Identity());
  CHECK(parts[0].mesh.vertices[1] == Vec3(1, 1, 1));  // world coordinates: collapsed, not lost
}
