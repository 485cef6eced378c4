// The renderer on EGL surfaceless, in process: the model shows up where it is, picking finds the
// part that is drawn at a pixel, required parts are red exactly where they are drawn.
#include <doctest/doctest.h>

#include <map>

#include "engine/io/load.h"
#include "ui/render/gl_context.h"
#include "ui/render/png_writer.h"
#include "ui/render/scene_renderer.h"
#include "ui/workbench/appearance.h"
#include "ui_test_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {

const char* kVise = DISMANTLE_TEST_DATA "/iv_vise/derived/vise.obj";
constexpr int W = 640, H = 480;

bool isRed(const std::uint8_t* p) { return p[0] > 120 && p[0] > 2 * p[1] && p[0] > 2 * p[2]; }

}  // namespace

TEST_CASE("headless render of a model has the model in it and picking finds its parts") {
  auto context = createHeadlessContext(W, H);
  const Assembly as = loadAssembly(kVise);
  SceneRenderer scene;
  scene.setAssembly(&as);
  OrbitCamera camera;
  camera.sceneRadius = float(as.diameter / 2);
  camera.fit(as.bbox, float(W) / H);
  scene.render(camera, W, H);
  const Image image = scene.target().read();
  writePng(testOutput("headless_vise.png"), image);
  SceneRenderer bare;
  bare.render(camera, W, H);
  const Image empty = bare.target().read();
  const double changed = fractionDifferent(image, empty, 24);
  MESSAGE("pixels that differ from the empty background: " << changed);
  CHECK(changed > 0.05);
  CHECK(changed < 0.95);
  // Where picking finds a part, the picture differs from the background, and vice versa.
  int hits = 0, agree = 0, samples = 0;
  for (int y = 8; y < H; y += 16)
    for (int x = 8; x < W; x += 16) {
      const auto p = scene.pick(camera, W, H, x, y);
      const std::uint8_t* a = image.pixel(x, y);
      const std::uint8_t* b = empty.pixel(x, y);
      const bool differs = std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 30;
      ++samples;
      agree += differs == p.has_value();
      if (p) {
        CHECK(*p >= 0);
        CHECK(*p < int(as.parts.size()));
        ++hits;
      }
    }
  CHECK(hits > 20);
  CHECK(double(agree) / samples > 0.97);
  CHECK_FALSE(scene.pick(camera, W, H, 1, 1).has_value());  // a corner is background
  CHECK_FALSE(scene.pick(camera, W, H, -5, 10).has_value());
  CHECK_FALSE(scene.pick(camera, W, H, W + 3, 10).has_value());
}

TEST_CASE("a required part is red exactly where it is drawn") {
  auto context = createHeadlessContext(W, H);
  Document doc;
  doc.assembly = std::make_shared<Assembly>(loadAssembly(kVise));
  doc.required.assign(doc.assembly->parts.size(), 0);
  SceneRenderer scene;
  scene.setAssembly(doc.assembly.get());
  OrbitCamera camera;
  camera.sceneRadius = float(doc.assembly->diameter / 2);
  camera.fit(doc.assembly->bbox, float(W) / H);
  // Which part covers which sample pixel (ID buffer), before any edit.
  std::map<std::pair<int, int>, int> owner;
  std::map<int, int> area;
  for (int y = 4; y < H; y += 8)
    for (int x = 4; x < W; x += 8)
      if (auto p = scene.pick(camera, W, H, x, y)) owner[{x, y}] = *p, ++area[*p];
  REQUIRE(area.size() >= 5);
  // Require the second-largest visible part, so it is neither the background nor everything.
  std::vector<std::pair<int, int>> byArea;
  for (auto [p, n] : area) byArea.push_back({n, p});
  std::sort(byArea.rbegin(), byArea.rend());
  const int required = byArea[1].second;
  doc.required[std::size_t(required)] = 1;
  for (RenderStyle style : {RenderStyle::Opaque, RenderStyle::Transparent}) {
    AppearanceInput in;
    in.style = style;
    scene.parts()->setAppearance(computeAppearance(doc, in));
    scene.render(camera, W, H);
    const Image image = scene.target().read();
    writePng(testOutput(std::string("required_") + styleName(style) + ".png"), image);
    int onRequired = 0, redOnRequired = 0, onOthers = 0, redOnOthers = 0;
    for (const auto& [xy, p] : owner) {
      const bool red = isRed(image.pixel(xy.first, xy.second));
      if (p == required) ++onRequired, redOnRequired += red;
      else ++onOthers, redOnOthers += red;
    }
    MESSAGE(styleName(style) << ": red on the required part " << redOnRequired << "/" << onRequired
                             << ", red elsewhere " << redOnOthers << "/" << onOthers);
    CHECK(double(redOnRequired) / onRequired > 0.85);
    if (style == RenderStyle::Opaque) CHECK(double(redOnOthers) / onOthers < 0.03);
  }
}

TEST_CASE("selection highlight and styles change the picture") {
  auto context = createHeadlessContext(W, H);
  Document doc;
  doc.assembly = std::make_shared<Assembly>(loadAssembly(kVise));
  doc.required.assign(doc.assembly->parts.size(), 0);
  SceneRenderer scene;
  scene.setAssembly(doc.assembly.get());
  OrbitCamera camera;
  camera.sceneRadius = float(doc.assembly->diameter / 2);
  camera.fit(doc.assembly->bbox, float(W) / H);
  auto shot = [&](const AppearanceInput& in) {
    scene.parts()->setAppearance(computeAppearance(doc, in));
    scene.render(camera, W, H);
    return scene.target().read();
  };
  AppearanceInput opaque;
  const Image base = shot(opaque);
  AppearanceInput transparent;
  transparent.style = RenderStyle::Transparent;
  CHECK(fractionDifferent(base, shot(transparent), 20) > 0.02);
  AppearanceInput selected;
  selected.selection = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  const Image sel = shot(selected);
  writePng(testOutput("selected.png"), sel);
  CHECK(fractionDifferent(base, sel, 20) > 0.005);
  // Rendering the same thing twice gives the same picture.
  CHECK(fractionDifferent(base, shot(opaque), 2) < 0.001);
}
