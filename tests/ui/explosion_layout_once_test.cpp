// The explosion is laid out once per plan and view (it is quadratic in the partitions): the
// scene rebuild draws that layout, and framing on F and the floor take it again instead of laying
// it out anew; another view preset lays it out once for that preset's camera (and going back
// takes the one made before); an edit of the problem or another up axis lays it out again.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "ui/render/gl_context.h"
#include "ui/workbench/scene_composition.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {

// The largest |NDC| coordinate of a corner of the parts' boxes where the explosion, laid out
// afresh here, puts them: at most 1 when all of them are in view.
float worstCorner(Workbench& wb, ViewPreset preset) {
  const Image view = settledView(wb);
  const Assembly& as = *wb.document().assembly;
  const ExplosionFor laidOutFor{wb.camera().zUp, preset, float(view.width) / float(view.height)};
  const ExplosionLayout layout = wb.planSession()->planner().explosion(explosionParams(laidOutFor));
  REQUIRE(layout.partOffset.size() == as.parts.size());
  std::vector<Eigen::Vector3f> corners;
  for (int p = 0; p < int(as.parts.size()); ++p)
    addCorners(corners, as.partBox(p).translated(layout.partOffset[std::size_t(p)]));
  const float W = float(view.width), H = float(view.height);
  float worst = 0;
  for (const Eigen::Vector3f& c : corners) {
    Eigen::Vector2f px;
    REQUIRE(wb.camera().project(c, W, H, px));
    worst = std::max({worst, std::abs(px.x() / W * 2 - 1), std::abs(px.y() / H * 2 - 1)});
  }
  return worst;
}

}  // namespace

TEST_CASE("framing on F or a view preset takes the explosion the scene was drawn with, laid out once per plan and view") {
  freshCache("cache_explosion_once");
  auto context = createHeadlessContext(900, 600);
  Workbench wb(*context, "");
  openPressStarter(wb);  // planned, platen required, in the explosion preview
  REQUIRE(wb.explosionShown());
  wb.setViewPreset(ViewPreset::Iso);
  const OrbitCamera fitted = wb.camera();
  std::uint64_t before = explosionsLaidOut();
  REQUIRE(wb.runShortcut("F"));
  CHECK(explosionsLaidOut() == before);
  wb.setViewPreset(ViewPreset::Front);  // laid out for the front camera, once
  wb.fitView(false);
  CHECK(worstCorner(wb, ViewPreset::Front) < 1.0f);
  CHECK(explosionsLaidOut() == before + 1);
  wb.setViewPreset(ViewPreset::Iso);  // the iso layout again, not laid out anew
  CHECK(wb.camera().distance == doctest::Approx(fitted.distance));
  CHECK((wb.camera().target - fitted.target).norm() <= 1e-5f * fitted.distance);
  wb.setExplosion(false);
  wb.setExplosion(true);  // the same plan: the same layout
  settledView(wb);
  CHECK(explosionsLaidOut() == before + 1);
  ++before;

  // Another problem is another plan, laid out once for the fit and the drawing, framed as drawn.
  wb.setExplosion(false);
  wb.setRequired({part(wb, "handle_knob")}, true);
  settledView(wb);  // the planning view lays none out
  CHECK(explosionsLaidOut() == before);
  wb.setExplosion(true);
  settledView(wb);
  CHECK(explosionsLaidOut() == before + 1);
  REQUIRE(wb.runShortcut("F"));
  CHECK(worstCorner(wb, ViewPreset::Iso) < 1.0f);
  CHECK(worstCorner(wb, ViewPreset::Iso) > 0.8f);  // snug: framed on these parts, not on an earlier layout
  CHECK(explosionsLaidOut() == before + 1);
  // Another up axis is another layout (the explosion is laid out for its iso camera).
  wb.setUpAxis(wb.camera().zUp ? UpAxis::Y : UpAxis::Z);
  settledView(wb);
  CHECK(explosionsLaidOut() == before + 2);
}

TEST_CASE("a view wider than 2:1 draws the explosion laid out for its width") {
  // The screen separation holds for views up to the width the layout assumed (explosion_screen.h):
  // the window's 3D view at 3 to 4 times as wide as tall draws the layout made for 4:1, not 2:1's.
  freshCache("cache_explosion_wide");
  auto context = createHeadlessContext(2000, 420);
  Workbench wb(*context, "");
  openPressStarter(wb);
  wb.setLabels(true);
  const Image view = settledView(wb);
  const float W = float(view.width), H = float(view.height);
  REQUIRE(W / H > 2.0f);
  const nlohmann::json labels = nlohmann::json::parse(wb.stateJson()).at("labels");
  const Document& doc = wb.document();
  const std::vector<SequenceStep>& seq = doc.plan->plan().sequence;
  REQUIRE(labels.size() == seq.size());
  // Each label points at its partition where a layout puts it, seen by the window's camera.
  auto worstMiss = [&](const ExplosionFor& laidOutFor) {
    const ExplosionLayout layout = wb.planSession()->planner().explosion(explosionParams(laidOutFor));
    float worst = 0;
    for (std::size_t i = 0; i < seq.size(); ++i) {
      Aabb box;
      for (int q : doc.plan->planner().tree().node(seq[i].partition).parts)
        box.extend(doc.assembly->partBox(q).translated(layout.partOffset[std::size_t(q)]));
      Eigen::Vector2f px;
      REQUIRE(wb.camera().project(box.center().cast<float>(), W, H, px));
      worst = std::max(worst, (px - Eigen::Vector2f(labels[i]["anchor"][0], labels[i]["anchor"][1])).norm());
    }
    return worst;
  };
  const bool zUp = wb.camera().zUp;
  MESSAGE("view " << W << "x" << H << ": labels off the wide layout by " << worstMiss({zUp, ViewPreset::Iso, W / H})
                  << " px, off the 2:1 one by " << worstMiss({zUp, ViewPreset::Iso, 2.0f}) << " px");
  CHECK(worstMiss({zUp, ViewPreset::Iso, W / H}) < 0.5f);
  CHECK(worstMiss({zUp, ViewPreset::Iso, 2.0f}) > 2.0f);
}
