// The render benchmark (`orbit N [PATH]`): N frames, each redrawing the 3D view from a camera one
// step further around (a full turn in all), timed; it reports the triangles the scene drew.
#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_util.h"
#include "ui/render/gl_context.h"
#include "ui/workbench/script.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle::ui;

TEST_CASE("orbit N redraws N frames around the model and reports times and triangles drawn") {
  freshCache("cache_orbit");
  const std::string report = testOutput("orbit_press.json");
  std::filesystem::remove(report);
  auto context = createHeadlessContext(800, 600);
  Workbench wb(*context, "");
  wb.setAutoPreprocess(false);
  wb.openFile(DISMANTLE_SOURCE_DIR "/samples/press.obj");
  frameUntilIdle(wb);
  REQUIRE(wb.document().hasModel());
  const float yaw0 = wb.camera().yaw;
  const auto drawn0 = wb.scene().drawnFrames();
  constexpr int kFrames = 12;
  wb.setScript(std::make_unique<ScriptRunner>("orbit.txt", parseScriptText("orbit 12 " + report + "\n", "orbit.txt")));
  for (int i = 0; i < 100 && !wb.scriptFinished(); ++i) wb.frame();
  REQUIRE(wb.scriptFinished());
  REQUIRE_FALSE(wb.scriptFailed());
  CHECK(wb.scene().drawnFrames() - drawn0 >= kFrames);  // every benchmark frame drew the view
  CHECK(wb.camera().yaw == doctest::Approx(yaw0 + 6.28318530718f).epsilon(1e-4));  // one full turn
  const auto j = nlohmann::json::parse(readText(report));
  CHECK(j["frames"] == kFrames);
  CHECK(j["triangles_drawn"] == wb.document().assembly->triangleCount());  // all parts shown
  CHECK(j["median_ms"].get<double>() > 0);
  CHECK(j["p90_ms"].get<double>() >= j["median_ms"].get<double>());
  CHECK(j["max_ms"].get<double>() >= j["p90_ms"].get<double>());
  CHECK(j["view"][0].get<int>() > 100);

  // Hidden parts are not drawn and do not count.
  const dismantle::Assembly& as = *wb.document().assembly;
  std::vector<PartAppearance> look(as.parts.size());
  look[0].visible = false;
  wb.scene().parts()->setAppearance(look);
  CHECK(wb.scene().drawnTriangles() ==
        as.triangleCount() - as.groups[std::size_t(as.parts[0].group)].shape.triangleCount());
}
