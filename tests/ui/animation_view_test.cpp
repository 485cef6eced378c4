// The animation view (thesis §4.2.5, SPEC §5) in the Workbench, in process (EGL), on the press
// with the platen required: one snapshot per phase with its actors in red, re-rendered only when
// the plan changes; Space steps to the next preview; the preview and the animation move the
// actors (their red pixels move); small actors get the red ring and a close-up inset, a large
// one neither; nothing is redrawn while a preview stands still.
#include <doctest/doctest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "ui/render/gl_context.h"
#include "ui/render/visual_cues.h"
#include "ui/workbench/animation_view.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;
using nlohmann::json;

namespace {

const std::string kPress = DISMANTLE_SOURCE_DIR "/samples/press.obj";

// The actors' bright red (kActorRed), not the muted group colours nor the ring's dark edge.
bool actorRed(const std::uint8_t* p) { return p[0] > 170 && p[1] < 90 && p[2] < 90; }

struct RedBlob {
  int count = 0;
  double x = 0, y = 0;  // centroid
};
RedBlob redBlob(const Image& im) {
  RedBlob b;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (actorRed(im.pixel(x, y))) ++b.count, b.x += x, b.y += y;
  if (b.count) b.x /= b.count, b.y /= b.count;
  return b;
}

// Fraction of points on the circle (view pixels, y down) that are ring red.
double ringCoverage(const Image& im, double cx, double cy, double r) {
  int red = 0, n = 0;
  for (int k = 0; k < 360; ++k) {
    const int x = int(std::lround(cx + r * std::cos(k * 3.14159265 / 180))),
              y = int(std::lround(cy + r * std::sin(k * 3.14159265 / 180)));
    if (x < 0 || y < 0 || x >= im.width || y >= im.height) continue;
    ++n;
    red += actorRed(im.pixel(x, y));
  }
  return n ? double(red) / n : 0;
}

// Fraction of the inset's frame (the 2-pixel border outside insetRect(k)) that is cue red.
double insetFrame(const Image& im, int k) {
  const Eigen::Vector4f r = insetRect(k, im.width, im.height);
  int red = 0, n = 0;
  for (int x = int(r.x()); x < int(r.x() + r.z()); x += 3) {
    for (int y : {int(r.y()) - 1, int(r.y() + r.w())}) {
      ++n;
      red += actorRed(im.pixel(x, y));
    }
  }
  return n ? double(red) / n : 0;
}

json state(const Workbench& wb) { return json::parse(wb.stateJson())["animation"]; }

}  // namespace

TEST_CASE("animation view: snapshots, Space, previews and animation move the actors, rings and close-ups") {
  freshCache("cache_animation_view");
  auto context = createHeadlessContext(1280, 800);
  Workbench wb(*context, "");
  wb.setAutoPreprocess(false);
  wb.openFile(kPress);
  frameUntilIdle(wb);
  wb.setFixed({part(wb, "base")}, true);  // samples/README.md: the press's base plate is fixed
  wb.runPreprocess();
  frameUntilIdle(wb, 300);
  REQUIRE(wb.planSession() != nullptr);
  wb.setRequired({part(wb, "platen")}, true);
  const PlanResult& plan = wb.planSession()->plan();
  REQUIRE(plan.solved);
  const std::size_t phases = plan.phases.size();
  REQUIRE(phases >= 3);

  const Image planning = settledView(wb);
  wb.setAnimation(true);
  REQUIRE(wb.animationShown());
  settledView(wb);
  json a = state(wb);
  CHECK(a["on"] == true);
  CHECK(a["phase"] == 0);
  CHECK(a["stage"] == "preview");

  {  // one snapshot per phase, each with its actors in red, rendered again only for a plan edit
    REQUIRE(a["snapshots"] == phases);
    REQUIRE(a["snapshot_rects"].size() == phases);
    CHECK(a["snapshot_renders"] == 1);
    const auto& shots = wb.animation().snapshots();
    for (std::size_t k = 0; k < phases; ++k) {
      const Image im = shots.read(k);
      CHECK(im.width == PhaseSnapshots::kWidth);
      CHECK_MESSAGE(redBlob(im).count > 10, "phase " << k << ": no red actors in its snapshot");
      if (k > 0) CHECK(fractionDifferent(im, shots.read(k - 1), 20) > 0.002);
    }
    // The window shows each picture where the state says (the strip is really drawn).
    const std::string shot = testOutput("animation_window.png");
    wb.requestScreenshot(shot);
    wb.frame();
    const Image window = loadPng(shot);
    REQUIRE(window.width == 1280);
    int visible = 0;  // a long plan's strip scrolls: check the pictures that fit in it
    for (std::size_t k = 0; k < phases; ++k) {
      const Image im = shots.read(k);
      const int x0 = a["snapshot_rects"][k][0].get<int>(), y0 = a["snapshot_rects"][k][1].get<int>();
      if (x0 + im.width > a["strip"][0].get<float>() + a["strip"][2].get<float>()) continue;
      ++visible;
      int same = 0;
      for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
          const std::uint8_t *p = im.pixel(x, y), *q = window.pixel(x0 + x, y0 + y);
          same += std::abs(p[0] - q[0]) <= 12 && std::abs(p[1] - q[1]) <= 12 && std::abs(p[2] - q[2]) <= 12;
        }
      CHECK_MESSAGE(same > 0.9 * im.width * im.height, "snapshot " << k << " is not drawn in the strip");
    }
    CHECK(visible >= 3);
    // The strip lies under the 3D view, inside the viewport.
    const json vp = json::parse(wb.stateJson())["viewport"];
    CHECK(a["strip"][1].get<float>() >= a["view"][1].get<float>() + a["view"][3].get<float>() - 1);
    CHECK(a["strip"][1].get<float>() + a["strip"][3].get<float>() <= vp[1].get<float>() + vp[3].get<float>() + 1);
    wb.setStyle(RenderStyle::Transparent);  // not a plan change: the pictures stay
    settledView(wb);
    CHECK(state(wb)["snapshot_renders"] == 1);
    wb.setRequired({part(wb, "handle_knob")}, true);  // a plan edit: the pictures are made again
    settledView(wb);
    CHECK(state(wb)["snapshot_renders"] == 2);
    wb.setRequired({part(wb, "handle_knob")}, false);
    wb.setStyle(RenderStyle::Opaque);
  }

  {  // Space steps to the next preview, Right animates, Space confirms and moves on
    CHECK(wb.runShortcut("Space"));
    settledView(wb);
    CHECK(state(wb)["phase"] == 1);
    CHECK(wb.runShortcut("Right"));
    settledView(wb);
    CHECK(state(wb)["stage"] == "animating");
    CHECK(state(wb)["phase"] == 1);
    CHECK(wb.runShortcut("Space"));
    settledView(wb);
    CHECK(state(wb)["phase"] == 2);
    CHECK(state(wb)["stage"] == "preview");
    CHECK(wb.runShortcut("Left"));
    CHECK(wb.runShortcut("Escape"));
    settledView(wb);
    CHECK_FALSE(wb.animationShown());
    CHECK(fractionDifferent(settledView(wb), planning, 12) < 0.01);  // the planning view and its camera are back
  }

  {  // the preview and the animation move the actor; a large one gets no cue
    wb.setAnimation(true);
    const int last = int(phases) - 1;  // the platen's phase
    wb.selectPhase(last);
    wb.holdAnimation(0);
    const Image start = settledView(wb);
    wb.holdAnimation(0.5 * wb.animation().period());
    const Image mid = settledView(wb);
    wb.selectPhase(last);
    const Image preview = settledView(wb);
    const RedBlob b0 = redBlob(start), b1 = redBlob(mid), b2 = redBlob(preview);
    MESSAGE("platen's red centroid: start " << b0.x << "," << b0.y << "  mid " << b1.x << "," << b1.y << "  preview "
                                            << b2.x << "," << b2.y);
    REQUIRE(b0.count > 500);
    CHECK(std::hypot(b1.x - b0.x, b1.y - b0.y) > 5);
    CHECK(std::hypot(b2.x - b0.x, b2.y - b0.y) > 20);
    CHECK(fractionDifferent(start, mid, 20) > 0.01);
    a = state(wb);
    REQUIRE(a["actors"].size() == 1);
    CHECK(a["actors"][0]["cue"] == "none");
    CHECK(insetFrame(preview, 0) < 0.1);
    // Standing still, the view is not drawn again.
    const std::uint64_t drawn = wb.scene().drawnFrames();
    for (int i = 0; i < 5; ++i) wb.frame();
    CHECK(wb.scene().drawnFrames() == drawn);
    wb.animatePhase();  // animating: every frame moves it
    for (int i = 0; i < 5; ++i) wb.frame();
    CHECK(wb.scene().drawnFrames() >= drawn + 4);
  }

  {  // small actors get a ring (at least a tenth of the view) and a close-up inset
    int small = -1;
    for (std::size_t k = 0; k < phases && small < 0; ++k) {
      wb.selectPhase(int(k));
      settledView(wb);
      const json actors = state(wb)["actors"];  // a named copy: a loop over a temporary's member dangles
      for (const auto& e : actors)
        if (e["cue"] == "ring+closeup") small = int(k);
    }
    REQUIRE(small >= 0);
    const Image im = settledView(wb);
    a = state(wb);
    const float vx = a["view"][0], vy = a["view"][1];
    int insets = 0;
    for (const auto& e : a["actors"]) {
      if (e["cue"] != "ring+closeup") continue;
      MESSAGE(e["partition"] << ": projected diameter " << e["projected_diameter"] << " px, ring " << e["ring_radius"]);
      CHECK(e["projected_diameter"].get<float>() < 0.1f * std::max(im.width, im.height));
      CHECK(e["ring_radius"].get<float>() >= 0.1f * std::max(im.width, im.height));
      CHECK(ringCoverage(im, e["ring_centre"][0].get<double>() - vx, e["ring_centre"][1].get<double>() - vy,
                         e["ring_radius"].get<double>()) > 0.6);
      insets += e["inset"].get<bool>();
    }
    REQUIRE(insets >= 1);
    for (int k = 0; k < insets; ++k) CHECK(insetFrame(im, k) > 0.9);
  }
}
