// The ground grid (issue 5): it lies under the model's box along the view's up axis, shows below
// the model, never covers a part, is not in the ID buffer, toggles with G, and is remembered.
#include "ui/render/ground_plane.h"

#include <doctest/doctest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "ui/render/gl_context.h"
#include "ui/render/png_writer.h"
#include "ui/workbench/settings.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {
const std::string kVise = DISMANTLE_TEST_DATA "/iv_vise/derived/vise.obj";  // +Y up
const std::string kPress = DISMANTLE_SOURCE_DIR "/samples/press.obj";       // +Z up

int maxDifference(const std::uint8_t* a, const std::uint8_t* b) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
  return d;
}
}  // namespace

TEST_CASE("the ground lies under the box along the up axis with a round cell") {
  const Aabb box{Vec3(-3, 10, 100), Vec3(5, 14, 130)};
  for (bool zUp : {false, true}) {
    CAPTURE(zUp);
    const GroundPlane g = groundUnder(box, zUp);
    const int up = zUp ? 2 : 1;
    CHECK(g.shown);
    CHECK(g.zUp == zUp);
    CHECK(g.height < box.lo[up]);
    CHECK(g.height > box.lo[up] - 0.05 * box.diagonal());
    CHECK(g.centre[up] == doctest::Approx(g.height));
    for (int k = 0; k < 3; ++k)
      if (k != up) CHECK(g.centre[k] == doctest::Approx(box.center()[k]));
    CHECK(g.radius > box.diagonal());  // reaches past the model, where it has faded out
    const double cells = box.diagonal() / g.cell;
    CHECK(cells >= 8);
    CHECK(cells <= 40);
    const double mantissa = g.cell / std::pow(10.0, std::floor(std::log10(g.cell) + 1e-9));
    CHECK((std::abs(mantissa - 1) < 1e-4 || std::abs(mantissa - 2) < 1e-4 || std::abs(mantissa - 5) < 1e-4));
  }
  CHECK_FALSE(groundUnder(Aabb{}, false).shown);
}

TEST_CASE("the ground shows below the model, never over it, and clicks go through it") {
  freshCache("cache_ground");
  auto context = createHeadlessContext(900, 600);
  Workbench wb(*context, "");
  wb.setAutoPreprocess(false);  // the picture alone matters here
  wb.openFile(kVise);
  frameUntilIdle(wb);
  REQUIRE(wb.document().hasModel());
  CHECK(wb.groundShown());  // on by default
  CHECK(nlohmann::json::parse(wb.stateJson())["ground"] == true);
  const Image on = settledView(wb);
  writePng(testOutput("ground_on.png"), on);
  const int w = on.width, h = on.height;
  // The ID buffer with the ground on; the model's extent on screen from it.
  std::vector<int> ids;
  int top = h, bottom = -1, left = w, right = -1;
  for (int y = 2; y < h; y += 6)
    for (int x = 2; x < w; x += 6) {
      const auto hit = wb.scene().pick(wb.camera(), w, h, x, y);
      ids.push_back(hit ? *hit : -1);
      if (hit)
        top = std::min(top, y), bottom = std::max(bottom, y), left = std::min(left, x), right = std::max(right, x);
    }
  REQUIRE(bottom > top);
  REQUIRE(bottom < h - 40);  // room below the model to look at

  REQUIRE(wb.runShortcut("G"));
  CHECK_FALSE(wb.groundShown());
  const Image off = settledView(wb);
  CHECK_FALSE(wb.scene().ground().shown);
  writePng(testOutput("ground_off.png"), off);

  // Below the model (under its screen box, between its left and right ends), the ground shows.
  int below = 0, belowChanged = 0;
  for (int y = bottom + 10; y < std::min(h, bottom + 80); y += 2)
    for (int x = left; x <= right; x += 2) ++below, belowChanged += maxDifference(on.pixel(x, y), off.pixel(x, y)) > 4;
  MESSAGE("pixels below the model changed by the ground: " << belowChanged << "/" << below);
  CHECK(double(belowChanged) / below > 0.5);

  // Picking is the same without the ground, and where a part is drawn the ground changes nothing
  // (it never covers a part; silhouette pixels may blend with it).
  int k = 0, onParts = 0, partChanged = 0, pickChanged = 0;
  for (int y = 2; y < h; y += 6)
    for (int x = 2; x < w; x += 6, ++k) {
      const auto hit = wb.scene().pick(wb.camera(), w, h, x, y);
      pickChanged += (hit ? *hit : -1) != ids[std::size_t(k)];
      if (!hit) continue;
      ++onParts;
      partChanged += maxDifference(on.pixel(x, y), off.pixel(x, y)) > 8;
    }
  CHECK(pickChanged == 0);
  REQUIRE(onParts > 100);
  MESSAGE("part pixels changed by the ground: " << partChanged << "/" << onParts);
  CHECK(double(partChanged) / onParts < 0.03);

  // G again brings it back, the same picture as before.
  REQUIRE(wb.runShortcut("G"));
  CHECK(fractionDifferent(on, settledView(wb), 2) < 0.001);
  CHECK(wb.scene().ground().shown);
  // With the model closed there is nothing to stand on: no ground, though the setting stays on.
  wb.closeDocument();
  wb.frame();
  CHECK_FALSE(wb.scene().ground().shown);
  CHECK(wb.groundShown());
}

TEST_CASE("the ground follows the up axis and is remembered in the settings") {
  freshCache("cache_ground_up");
  const std::string settings = testOutput("ground_settings/workbench.json");
  std::filesystem::remove(settings);
  auto context = createHeadlessContext(640, 480);
  {
    Workbench wb(*context, settings);
    wb.setAutoPreprocess(false);
    wb.openFile(kPress);
    frameUntilIdle(wb);
    REQUIRE(wb.document().hasModel());
    const Aabb& box = wb.document().assembly->bbox;
    CHECK(wb.camera().zUp);
    CHECK(wb.scene().ground().zUp);
    CHECK(wb.scene().ground().height < box.lo.z());
    wb.setUpAxis(UpAxis::Y);
    wb.frame();
    CHECK_FALSE(wb.scene().ground().zUp);
    CHECK(wb.scene().ground().height < box.lo.y());
    wb.setGround(false);
    wb.frame();
    CHECK_FALSE(wb.scene().ground().shown);
  }  // saves the settings
  CHECK_FALSE(loadSettings(settings).ground);
  Workbench again(*context, settings);
  CHECK_FALSE(again.groundShown());
}
