// The explosion preview's static motion blur (thesis §4.2.4.2) and guidelines, in process on
// EGL: the frame weights, the blurred image against the thesis's accumulation of fully drawn
// sharp frames (which also proves that drawing the parts that stay only once changes nothing),
// ghosts along the path, persistence, the skipped identical frame, blur only at rest, and the
// guidelines' geometry.
#include <doctest/doctest.h>

#include <cmath>
#include <numeric>

#include "engine/core/task.h"
#include "engine/io/load.h"
#include "engine/preprocess/pipeline.h"
#include "ui/plan/explosion_guidelines.h"
#include "ui/render/gl_context.h"
#include "ui/render/motion_blur.h"
#include "ui/render/png_writer.h"
#include "ui/render/scene_renderer.h"
#include "ui/workbench/appearance.h"
#include "ui_test_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {

const std::string kCrate = DISMANTLE_SOURCE_DIR "/samples/crate.obj";
constexpr int W = 480, H = 360;

// The crate with its lid and the large cargo lifted by hand (as an explosion would), framed so
// both the home and the lifted places are in view.
struct LiftedCrate {
  std::shared_ptr<Assembly> as = std::make_shared<Assembly>(loadAssembly(kCrate));
  Document doc;
  std::vector<PartAppearance> look;
  OrbitCamera camera;
  Vec3 lift;
  LiftedCrate() {
    doc.assembly = as;
    doc.required.assign(as->parts.size(), 0);
    doc.required[std::size_t(*as->findPart("cargo_large"))] = 1;
    look = computeAppearance(doc, AppearanceInput{});
    lift = Vec3(0, 0, 1.2 * (as->bbox.hi.z() - as->bbox.lo.z()));
    for (const char* moved : {"lid", "cargo_large"}) look[std::size_t(*as->findPart(moved))].displacement = lift.cast<float>();
    camera.zUp = true;
    camera.sceneRadius = float(as->diameter);
    Aabb shown = as->bbox;
    shown.extend(as->bbox.translated(lift));
    camera.fit(shown, float(W) / H);
  }
  std::vector<PartAppearance> scaled(float travel) const {
    std::vector<PartAppearance> out = look;
    for (PartAppearance& a : out) a.displacement *= travel;
    return out;
  }
  // The lifted cargo's path midway, on screen.
  Eigen::Vector2f midway() const {
    const Vec3 c = as->partBox(*as->findPart("cargo_large")).center() + 0.5 * lift;
    Eigen::Vector2f px;
    camera.project(c.cast<float>(), W, H, px);
    return px;
  }
};

Image shot(SceneRenderer& scene, const OrbitCamera& camera, const std::vector<PartAppearance>& look,
           const MotionBlurParams& blur) {
  scene.parts()->setAppearance(look);
  scene.setMotionBlur(blur);
  scene.render(camera, W, H);
  return scene.target().read();
}

int channelDistance(const std::uint8_t* a, const std::uint8_t* b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

}  // namespace

TEST_CASE("motion blur weights sum to one and grow towards the final frame") {
  for (const MotionBlurParams p : {MotionBlurParams{16, 0.5f}, MotionBlurParams{16, 0.9f}, MotionBlurParams{4, 0.3f},
                                   MotionBlurParams{1, 0.5f}}) {
    CAPTURE(p.frames);
    CAPTURE(p.persistence);
    const std::vector<double> w = motionBlurWeights(p);
    REQUIRE(w.size() == std::size_t(p.frames) + 1);
    CHECK(std::accumulate(w.begin(), w.end(), 0.0) == doctest::Approx(1.0));
    // The thesis's acc·P + frame·(1 − P): neighbouring frames differ by the factor P.
    for (std::size_t i = 0; i + 1 < w.size(); ++i) CHECK(w[i] == doctest::Approx(w[i + 1] * p.persistence));
  }
  const std::vector<double> sharp = motionBlurWeights({8, 0.0f});
  CHECK(sharp.back() == doctest::Approx(1.0));  // persistence 0: only the final place
  for (double w : motionBlurWeights({8, 1.0f})) CHECK(w == doctest::Approx(1.0 / 9));  // 1: the plain mean
}

TEST_CASE("the blurred preview is the accumulation of sharp frames drawn in full") {
  auto context = createHeadlessContext(W, H);
  LiftedCrate crate;
  SceneRenderer scene;
  scene.setAssembly(crate.as.get());
  const MotionBlurParams blur{8, 0.6f};
  const Image blurred = shot(scene, crate.camera, crate.look, blur);
  writePng(testOutput("blur_crate.png"), blurred);
  // The reference draws every part in every frame, moved ones at L_i = i/N·L_F, and folds the
  // frames with the weights in double precision.
  const std::vector<double> w = motionBlurWeights(blur);
  std::vector<double> acc(blurred.rgba.size(), 0.0);
  for (int i = 0; i <= blur.frames; ++i) {
    const Image f = shot(scene, crate.camera, crate.scaled(float(i) / blur.frames), MotionBlurParams{});
    for (std::size_t k = 0; k < acc.size(); ++k) acc[k] += w[std::size_t(i)] * f.rgba[k];
  }
  int off = 0, far = 0;
  for (std::size_t k = 0; k < acc.size(); k += 4)
    for (int c = 0; c < 3; ++c) {
      const double d = std::abs(acc[k + std::size_t(c)] - blurred.rgba[k + std::size_t(c)]);
      off += d > 2.5;  // 8-bit frames and a half-float sum round a little
      far += d > 8;
    }
  MESSAGE("channels off by more than 2.5: " << off << ", by more than 8: " << far);
  CHECK(double(off) / (W * H * 3) < 0.002);
  CHECK(far == 0);
}

TEST_CASE("blur leaves ghosts along the path, persistence changes them, identical frames are skipped") {
  auto context = createHeadlessContext(W, H);
  LiftedCrate crate;
  SceneRenderer scene;
  scene.setAssembly(crate.as.get());
  const Image sharp = shot(scene, crate.camera, crate.look, MotionBlurParams{});
  const Image blurred = shot(scene, crate.camera, crate.look, kDefaultExplosionBlur);
  const Image longTrail = shot(scene, crate.camera, crate.look, MotionBlurParams{16, 0.9f});
  writePng(testOutput("blur_sharp.png"), sharp);
  writePng(testOutput("blur_default.png"), blurred);
  writePng(testOutput("blur_persistence_0.9.png"), longTrail);
  // Midway along the path there is nothing in the sharp preview, a red ghost of the cargo in
  // the blurred one, a stronger one with the longer trail.
  const Eigen::Vector2f m = crate.midway();
  REQUIRE(m.x() > 0);
  REQUIRE(m.y() > 0);
  const std::uint8_t* s = sharp.pixel(int(m.x()), int(m.y()));
  const std::uint8_t* b = blurred.pixel(int(m.x()), int(m.y()));
  const std::uint8_t* l = longTrail.pixel(int(m.x()), int(m.y()));
  MESSAGE("midway: sharp " << int(s[0]) << "," << int(s[1]) << "," << int(s[2]) << "  blurred " << int(b[0]) << ","
                           << int(b[1]) << "," << int(b[2]) << "  persistence 0.9 " << int(l[0]) << "," << int(l[1])
                           << "," << int(l[2]));
  CHECK(int(l[0]) - int(l[2]) > int(s[0]) - int(s[2]) + 20);  // redder than the background
  CHECK(channelDistance(b, s) > 3);
  CHECK(channelDistance(l, s) > channelDistance(b, s));
  CHECK(fractionDifferent(sharp, blurred, 12) > 0.01);
  CHECK(fractionDifferent(blurred, longTrail, 12) > 0.01);
  // Far from the path (the crate's front wall, bottom middle) the three agree.
  CHECK(channelDistance(sharp.pixel(W / 2, H - 30), blurred.pixel(W / 2, H - 30)) <= 2);
  // Nothing changed: no new frame; a different blur: a new one.
  const std::uint64_t drawn = scene.drawnFrames();
  CHECK_FALSE(scene.render(crate.camera, W, H));
  CHECK(scene.drawnFrames() == drawn);
  scene.setMotionBlur(MotionBlurParams{16, 0.9f});
  CHECK_FALSE(scene.render(crate.camera, W, H));  // the same parameters as the frame already there
  scene.setMotionBlur(MotionBlurParams{12, 0.9f});
  CHECK(scene.render(crate.camera, W, H));
  CHECK(scene.lastFrameBlurred());
  // Blur only at rest (the workbench): a moving camera gets sharp frames, the first frame at
  // rest the blur, then nothing is drawn again.
  scene.setBlurOnlyAtRest(true);
  OrbitCamera turned = crate.camera;
  turned.orbit(15, 0);
  CHECK(scene.render(turned, W, H));
  CHECK_FALSE(scene.lastFrameBlurred());
  const Image moving = scene.target().read();
  CHECK(scene.render(turned, W, H));
  CHECK(scene.lastFrameBlurred());
  CHECK(fractionDifferent(moving, scene.target().read(), 12) > 0.01);
  CHECK_FALSE(scene.render(turned, W, H));
}

TEST_CASE("guidelines run from each moved partition's home along its removal path to where it is shown") {
  auto context = createHeadlessContext(W, H);
  auto as = std::make_shared<Assembly>(loadAssembly(kCrate));
  PreprocessParams params;
  params.fixed = {"crate"};
  RecordingTaskContext ctx;
  auto info = std::make_shared<StaticInfo>(preprocess(*as, params, ctx, ""));
  PlanSession session(as, info);
  session.planner().setRequired(*session.planner().partitionByPartName("cargo_large"), true);
  REQUIRE(session.plan().solved);
  const ExplosionLayout layout = session.planner().explosion();
  const std::vector<Guideline> lines = explosionGuidelines(session, layout);
  REQUIRE(lines.size() == session.plan().sequence.size());  // lid, two small cargo, large cargo: all move
  for (const Guideline& g : lines) {
    CAPTURE(session.label(g.partition));
    REQUIRE(g.points.size() >= 2);
    Aabb home;
    for (int q : session.planner().tree().node(g.partition).parts) home.extend(as->partBox(q));
    CHECK((g.points.front() - home.center()).norm() < 1e-9);  // no nesting here: from the true home
    CHECK((g.points.back() - (home.center() + layout.partitionOffset.at(g.partition))).norm() < 1e-9);
    CHECK(g.points.back().z() > g.points.front().z());  // all leave upwards (+z)
  }
  // Drawn: dashes and start dots in the overlay, and pixels that differ from the view without.
  Document doc;
  doc.assembly = as;
  doc.required = session.requiredParts();
  std::vector<PartAppearance> look = computeAppearance(doc, AppearanceInput{});
  for (std::size_t p = 0; p < look.size(); ++p) look[p].displacement = layout.partOffset[p].cast<float>();
  SceneRenderer scene;
  scene.setAssembly(as.get());
  OrbitCamera camera;
  camera.zUp = true;
  camera.sceneRadius = float(as->diameter);
  camera.fit(layout.bounds, float(W) / H);
  const Image without = shot(scene, camera, look, MotionBlurParams{});
  addExplosionGuidelines(scene.overlay(), lines, as->diameter);
  CHECK(scene.overlay().counts().spheres == lines.size());
  CHECK(scene.overlay().counts().tubes > 3 * lines.size());  // dashed
  const Image with = shot(scene, camera, look, MotionBlurParams{});
  writePng(testOutput("guidelines_crate.png"), with);
  const double changed = fractionDifferent(without, with, 20);
  MESSAGE("pixels the guidelines change: " << changed);
  CHECK(changed > 0.0002);  // most of each line is inside the crate and the moved parts, hidden
  CHECK(changed < 0.05);  // thin lines, not a veil
}
