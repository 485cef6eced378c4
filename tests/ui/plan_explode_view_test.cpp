// `plan --explode --json` gives the layout the pictures show (issue 21 point 9): the one the view
// draws (explosionOf, laid out for the iso camera of the model's up axis, or with --camera and
// --aspect for render's --camera at that width), so a tool reading the JSON places each part where
// `render --view explosion` and the workbench draw it, and the JSON names that view.
#include <doctest/doctest.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "engine/io/load.h"
#include "engine/store/static_info_file.h"
#include "run_util.h"
#include "ui/workbench/scene_composition.h"
#include "ui/workbench/up_axis.h"
#include "ui_test_util.h"

using namespace dismantle;
using namespace dismantle::ui;

TEST_CASE("plan --explode: the JSON's offsets are the layout render draws, for the view it names") {
  const std::string model = DISMANTLE_SOURCE_DIR "/samples/press.obj", info = testOutput("plan_explode_press.dsi");
  const RunResult pre = runShell(dismantleBinary() + " preprocess '" + model + "' --fixed base -o '" + info + "'");
  REQUIRE_MESSAGE(pre.exitCode == 0, pre.err);
  // The default iso view, and the one render draws with --camera front at 4:1 (laid out for it).
  struct View {
    std::string args, camera;
    ViewPreset preset;
    float aspect;
  };
  std::vector<Vec3> isoOffsets;
  for (const View& view : {View{"", "iso", ViewPreset::Iso, 1.6f}, View{" --camera front --aspect 4", "front", ViewPreset::Front, 4}}) {
    CAPTURE(view.camera);
    const RunResult plan = runShell(dismantleBinary() + " plan '" + info + "' --require platen --explode --json" + view.args);
    REQUIRE_MESSAGE(plan.exitCode == 0, plan.err);
    const nlohmann::json j = nlohmann::json::parse(plan.out).at("explosion");

    Document doc;
    doc.path = model;
    doc.assembly = std::make_shared<Assembly>(loadAssembly(model));
    doc.info = std::make_shared<StaticInfo>(readStaticInfo(info));
    doc.plan = std::make_unique<PlanSession>(doc.assembly, doc.info);
    Planner& planner = doc.plan->planner();
    planner.setRequired(*planner.partitionByPartName("platen"), true);
    REQUIRE(doc.plan->plan().solved);
    const bool zUp = upAxisOfView(*doc.assembly, "{}") == UpAxis::Z;
    const ExplosionFor laidOutFor{zUp, view.preset, view.aspect};
    const ExplosionLayout layout = explosionOf(doc, laidOutFor);
    if (view.preset == ViewPreset::Iso) isoOffsets = layout.partOffset;
    int changed = 0;  // the front view's layout is its own
    for (std::size_t q = 0; q < isoOffsets.size(); ++q) changed += (isoOffsets[q] - layout.partOffset[q]).norm() > 1e-6;
    CHECK((view.preset == ViewPreset::Iso) == (changed == 0));

    // The view: the preset's camera of the up axis, with the spread the layout assumed.
    const ExplosionView v = *explosionParams(laidOutFor).view;
    CHECK(j.at("view").at("up_axis") == (zUp ? "z" : "y"));
    CHECK(j["view"]["camera"] == view.camera);
    CHECK(j["view"]["aspect"].get<double>() == doctest::Approx(laidOutFor.laidOutWidth()));
    for (int a = 0; a < 3; ++a) {
      CHECK(j["view"]["right"][a].get<double>() == doctest::Approx(v.right[a]));
      CHECK(j["view"]["up"][a].get<double>() == doctest::Approx(v.up[a]));
    }
    CHECK(j["view"]["spread"][0].get<double>() == doctest::Approx(v.spreadX));
    CHECK(j["view"]["spread"][1].get<double>() == doctest::Approx(v.spreadY));
    CHECK(v.spreadX > 0);  // laid out for a perspective camera

    // Every part where the picture puts it.
    const nlohmann::json& off = j.at("part_offsets");
    int moved = 0;
    for (std::size_t q = 0; q < layout.partOffset.size(); ++q) {
      const std::string& name = doc.assembly->parts[q].name;
      CAPTURE(name);
      const Vec3& o = layout.partOffset[q];
      if (o.squaredNorm() == 0) {
        CHECK_FALSE(off.contains(name));
        continue;
      }
      ++moved;
      REQUIRE(off.contains(name));
      for (int a = 0; a < 3; ++a)
        CHECK(off[name][a].get<double>() == doctest::Approx(o[a]).epsilon(1e-9).scale(doc.assembly->diameter));
    }
    MESSAGE(moved << " parts moved, each where the picture puts it");
    CHECK(moved >= 5);
  }
}
