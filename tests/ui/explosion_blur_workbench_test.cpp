// The explosion preview's blur in the workbench (in process, EGL): only the explosion preview
// blurs, the parameters are remembered in the settings and reported by dump-state, the script
// command `blur N [PERSISTENCE]` sets them and refuses bad values, naming the line.
#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "ui/render/gl_context.h"
#include "ui/workbench/script.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {
const std::string kCrate = DISMANTLE_SOURCE_DIR "/samples/crate.obj";

// Runs a script in the workbench until it ends; whether it failed.
bool runScript(Workbench& wb, const std::string& text) {
  wb.setScript(std::make_unique<ScriptRunner>("test.txt", parseScriptText(text, "test.txt")));
  for (int i = 0; i < 2000 && !wb.scriptFinished(); ++i) wb.frame();
  return wb.scriptFailed();
}
}  // namespace

TEST_CASE("the workbench blurs the explosion preview only, remembers the blur and scripts set it") {
  freshCache("cache_explosion_blur");
  const std::string settings = testOutput("explosion_blur_settings/workbench.json");
  std::filesystem::remove_all(std::filesystem::path(settings).parent_path());
  auto context = createHeadlessContext(900, 600);
  {
    Workbench wb(*context, settings);
    CHECK(wb.explosionBlur() == kDefaultExplosionBlur);
    REQUIRE_FALSE(runScript(wb, "autopreprocess off\nopen " + kCrate +
                                    "\nfix crate\npreprocess\nrequire cargo_large\nplan solved\nframes 2\n"));
    CHECK(wb.scene().motionBlur().frames == 0);  // the planning view: nothing moves, nothing blurs
    REQUIRE_FALSE(runScript(wb, "explode on\nblur 24 0.7\nframes 3\n"));
    CHECK(wb.explosionBlur() == MotionBlurParams{24, 0.7f});
    CHECK(wb.scene().motionBlur() == MotionBlurParams{24, 0.7f});
    CHECK(wb.scene().lastFrameBlurred());  // the camera rests after the fit
    const nlohmann::json state = nlohmann::json::parse(wb.stateJson());
    CHECK(state["blur"]["frames"] == 24);
    CHECK(state["blur"]["drawn_frames"] == 24);
    CHECK(state["blur"]["persistence"].get<double>() == doctest::Approx(0.7));
    REQUIRE_FALSE(runScript(wb, "blur 0\nframes 2\n"));
    CHECK(wb.scene().motionBlur().frames == 0);
    CHECK_FALSE(wb.scene().lastFrameBlurred());
    REQUIRE_FALSE(runScript(wb, "blur 8\nexplode off\nframes 2\n"));
    CHECK(wb.explosionBlur() == MotionBlurParams{8, kDefaultExplosionBlur.persistence});
    CHECK(wb.scene().motionBlur().frames == 0);  // remembered, but not drawn outside the explosion
    for (const char* bad : {"blur 65\n", "blur -1\n", "blur x\n", "blur 8 1.5\n", "blur 8 half\n"}) {
      CAPTURE(bad);
      CHECK(runScript(wb, bad));
    }
    CHECK(wb.explosionBlur() == MotionBlurParams{8, kDefaultExplosionBlur.persistence});  // unchanged by refusals
    wb.setExplosionBlur(MotionBlurParams{12, 0.25f});
    REQUIRE_FALSE(runScript(wb, "quit\n"));
  }
  Workbench again(*context, settings);
  CHECK(again.explosionBlur() == MotionBlurParams{12, 0.25f});
}
