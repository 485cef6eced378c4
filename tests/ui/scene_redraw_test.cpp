// The 3D view is drawn again only when something it shows changed (issue 5: with llvmpipe the
// view is most of a frame, and while preprocessing runs only the progress bars move): camera,
// size, look, parts' appearance and overlays each cause a redraw; nothing else does. In the
// workbench, frames while preprocessing runs mostly reuse the view.
#include <doctest/doctest.h>

#include "engine/io/load.h"
#include "ui/render/gl_context.h"
#include "ui/render/scene_renderer.h"
#include "ui/workbench/appearance.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;

TEST_CASE("the scene redraws when the camera, size, look, appearance or overlays change, and only then") {
  auto context = createHeadlessContext(320, 240);
  const Assembly as = loadAssembly(DISMANTLE_SOURCE_DIR "/samples/blocks_3x2x2.obj");
  SceneRenderer scene;
  scene.setAssembly(&as);
  OrbitCamera camera;
  camera.fit(as.bbox, 320.0f / 240);
  CHECK(scene.render(camera, 320, 240));
  const Image first = scene.target().read();
  CHECK_FALSE(scene.render(camera, 320, 240));
  CHECK(fractionDifferent(first, scene.target().read(), 0) == 0.0);  // the frame is still there
  camera.orbit(5, 0);
  CHECK(scene.render(camera, 320, 240));
  CHECK_FALSE(scene.render(camera, 320, 240));
  CHECK(scene.render(camera, 300, 240));
  scene.look().backgroundTop.x() += 0.1f;
  CHECK(scene.render(camera, 300, 240));
  scene.overlay().addSphere(Eigen::Vector3f::Zero(), 1.0f, {1, 0, 0, 1});
  CHECK(scene.render(camera, 300, 240));
  scene.parts();
  CHECK(scene.render(camera, 300, 240));
  CHECK_FALSE(scene.render(camera, 300, 240));
  scene.setAssembly(nullptr);
  CHECK(scene.render(camera, 300, 240));
}

TEST_CASE("while preprocessing runs, workbench frames reuse the 3D view") {
  freshCache("cache_redraw");
  auto context = createHeadlessContext(800, 600);
  Workbench wb(*context, "");
  wb.openFile(DISMANTLE_SOURCE_DIR "/samples/press.obj");
  int busyFrames = 0;
  std::uint64_t drawnBefore = 0;
  for (int i = 0; i < 2000 && busyFrames < 60; ++i) {
    wb.frame();
    if (!wb.preprocessing()) continue;
    if (busyFrames++ == 5) drawnBefore = wb.scene().drawnFrames();  // after the first layout frames
  }
  REQUIRE(busyFrames >= 60);
  CHECK(wb.scene().drawnFrames() - drawnBefore <= 2);
}
