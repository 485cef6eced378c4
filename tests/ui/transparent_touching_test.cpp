// Issue 21, point 8: in the transparent style, faces of touching parts do not flicker. In
// blocks_3x2x2 the cubes touch face to face; with one block required (opaque red) and the others
// see-through, the required block is seen through its neighbours, whose contact faces lie in the
// plane of its own faces (triangulated along the other diagonal). Moving the camera by a fraction
// of a pixel must not change which of those coplanar faces wins the depth test: the picture over
// the block stays the same, and it is the picture kept as a reference in tests/data.
#include <doctest/doctest.h>

#include "engine/io/load.h"
#include "ui/render/gl_context.h"
#include "ui/render/png_writer.h"
#include "ui/render/scene_renderer.h"
#include "ui/workbench/appearance.h"
#include "ui_test_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {

constexpr int W = 480, H = 320;

bool reddish(const std::uint8_t* p) { return p[0] > p[1] + 40 && p[0] > p[2] + 40; }

int maxChannelDifference(const std::uint8_t* a, const std::uint8_t* b) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
  return d;
}

}  // namespace

TEST_CASE("transparent style: the faces where parts touch do not fight in depth when the camera moves") {
  auto context = createHeadlessContext(W, H);
  Document doc;
  doc.assembly = std::make_shared<Assembly>(loadAssembly(DISMANTLE_SOURCE_DIR "/samples/blocks_3x2x2.obj"));
  const Assembly& as = *doc.assembly;
  REQUIRE(as.parts.size() == 12);
  doc.required.assign(as.parts.size(), 0);
  SceneRenderer scene;
  scene.setAssembly(&as);
  OrbitCamera camera;
  camera.sceneRadius = float(as.diameter / 2);
  camera.fit(as.bbox, float(W) / H);
  // The block farthest from the eye: everything of it that shows is seen through neighbours,
  // across the faces where they touch it.
  int far = 0;
  double farthest = -1;
  for (int p = 0; p < int(as.parts.size()); ++p) {
    const Aabb b = as.partBox(p);
    const Eigen::Vector3f centre = (0.5 * (b.lo + b.hi)).cast<float>();
    const double d = (centre - camera.eye()).norm();
    if (d > farthest) farthest = d, far = p;
  }
  doc.required[std::size_t(far)] = 1;
  AppearanceInput in;
  in.style = RenderStyle::Transparent;
  scene.parts()->setAppearance(computeAppearance(doc, in));

  auto shot = [&](float yawDelta) {
    OrbitCamera c = camera;
    c.yaw += yawDelta;
    scene.render(c, W, H);
    return scene.target().read();
  };
  // Where the required block is drawn: its image with every other block hidden.
  AppearanceInput alone = in;
  alone.hidden.assign(as.parts.size(), 1);
  alone.hidden[std::size_t(far)] = 0;
  scene.parts()->setAppearance(computeAppearance(doc, alone));
  const Image mask = shot(0);
  scene.parts()->setAppearance(computeAppearance(doc, in));
  // 1e-4 rad moves the view by about 1/20 of a pixel here: edges barely change, but the depth of
  // two coplanar faces triangulated differently decides anew at many pixels.
  const Image a = shot(0), b = shot(1e-4f), c = shot(2e-4f);
  writePng(testOutput("transparent_touching_blocks.png"), a);
  // Pixels well inside the required block's image (red with their 8 neighbours), so that the
  // sub-pixel motion of its outline does not count.
  int inside = 0, changed = 0;
  for (int y = 1; y + 1 < H; ++y)
    for (int x = 1; x + 1 < W; ++x) {
      bool all = true;
      for (int dy = -1; dy <= 1 && all; ++dy)
        for (int dx = -1; dx <= 1 && all; ++dx) all = reddish(mask.pixel(x + dx, y + dy));
      if (!all) continue;
      ++inside;
      const int moved = std::max(maxChannelDifference(a.pixel(x, y), b.pixel(x, y)),
                                 maxChannelDifference(a.pixel(x, y), c.pixel(x, y)));
      changed += moved > 6;
    }
  MESSAGE("inside the required block: " << inside << " pixels, " << changed << " change under a sub-pixel move");
  REQUIRE(inside > 2000);
  // Fighting faces changed 9.4 % of these pixels; without, 0.2 % change: the anti-aliased edges of
  // the see-through blocks in front that cross the red block's image.
  CHECK(double(changed) / inside < 0.005);

  // The same picture as the reference kept in tests/data (llvmpipe renders it the same way every
  // time; the tolerance leaves room for another Mesa's rounding at edges, not for a changed look).
  // A deliberate change of the look regenerates it: see tests/data/reference_screenshots/README.md.
  const Image reference = loadPng(DISMANTLE_TEST_DATA "/reference_screenshots/transparent_blocks.png");
  REQUIRE(reference.width == W);
  REQUIRE(reference.height == H);
  const double off = fractionDifferent(a, reference, 8);
  MESSAGE("pixels off the reference by more than 8: " << off);
  CHECK(off < 0.002);
}
