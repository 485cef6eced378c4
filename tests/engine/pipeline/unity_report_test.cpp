// Issue 18: a movable part that no evaluated action separates from a fixed part becomes one
// partition with it (a unity, SPEC §3.9); the log must say so instead of fusing it silently.
#include <doctest/doctest.h>

#include <algorithm>

#include "engine/core/task.h"
#include "engine/preprocess/pipeline.h"
#include "tests/engine/geometry/test_shapes.h"

using namespace dismantle;

namespace {

// A closed box with a closed cavity (the inner shell faces inwards).
Mesh hollowBox(const Vec3& lo, const Vec3& hi, const Vec3& innerLo, const Vec3& innerHi) {
  Mesh m = test::boxMesh(lo, hi);
  Mesh cavity = test::boxMesh(innerLo, innerHi);
  for (Tri& t : cavity.triangles) std::swap(t[1], t[2]);
  m.append(cavity);
  return m;
}

RawPart part(const std::string& name, Mesh mesh) {
  RawPart p;
  p.name = name;
  p.mesh = std::move(mesh);
  return p;
}

}  // namespace

TEST_CASE("a movable part trapped in a fixed part is reported, a free one is not") {
  std::vector<RawPart> parts = {part("housing", hollowBox(Vec3::Zero(), Vec3(4, 4, 4), Vec3(1, 1, 1), Vec3(3, 3, 3))),
                                part("trapped", test::boxMesh(Vec3(1.5, 1.5, 1.5), Vec3(2.5, 2.5, 2.5))),
                                part("outside", test::boxMesh(Vec3(5, 0, 0), Vec3(6, 1, 1)))};
  Assembly as = buildAssembly(parts, "memory", "memory");
  as.parts[0].fixed = true;
  PreprocessParams params;
  params.backend = "cpu";
  RecordingTaskContext ctx;
  const StaticInfo info = preprocess(as, params, ctx, "test:unity-report");
  const auto has = [&](int a, int b) {
    return std::find(info.unities.begin(), info.unities.end(), std::pair<int, int>{a, b}) != info.unities.end();
  };
  REQUIRE(has(0, 1));
  CHECK_FALSE(has(0, 2));
  int reports = 0;
  for (const std::string& w : info.warnings) {
    if (w.find("'trapped' cannot be separated from the fixed part 'housing'") != std::string::npos) ++reports;
    CHECK(w.find("'outside' cannot be separated") == std::string::npos);
  }
  CHECK(reports == 1);
}
