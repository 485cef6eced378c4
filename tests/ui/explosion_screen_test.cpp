// The explosion `render --view explosion` draws (issue 21 point 9: the press's platen drawn inside
// the crosshead, the crate's cargo boxes a hairline apart): the picture shows explosionOf's layout
// (each step's label where that layout puts its partition), and no two moved partitions (neither
// nested in the other) cover one another on screen, nor does one cover where it started: in the
// view's parallel projection and with the perspective render camera itself (explosion_screen.h),
// on the press, the crate and AS1 (its plate under six nuts, which the perspective brought
// together when the layout kept them apart only in the parallel projection).
#include <doctest/doctest.h>

#include <filesystem>
#include <memory>

#include "engine/core/task.h"
#include "engine/io/load.h"
#include "engine/preprocess/pipeline.h"
#include "ui/workbench/offscreen_view.h"
#include "ui/workbench/scene_composition.h"
#include "ui_test_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {

struct Sample {
  std::string file, fixed, required;
};

bool nestedIn(const PartitionTree& t, int x, int y) {  // x is y or below it
  for (int a = x; a >= 0; a = t.node(a).parent)
    if (a == y) return true;
  return false;
}

// The partition's parts' boxes, each moved by its part's offset.
Aabb boxOf(const Assembly& as, const PartitionTree& t, int x, const std::vector<Vec3>& offset) {
  Aabb b;
  for (int q : t.node(x).parts) b.extend(as.partBox(q).translated(offset[std::size_t(q)]));
  return b;
}

bool apart(const Eigen::Vector4f& a, const Eigen::Vector4f& b) {
  return a[2] <= b[0] || b[2] <= a[0] || a[3] <= b[1] || b[3] <= a[1];
}

}  // namespace

TEST_CASE("render --view explosion: the moved partitions of the press, the crate and AS1 are apart on screen") {
  const int W = 640, H = 400;
  const std::string samples = DISMANTLE_SOURCE_DIR "/samples/";
  for (const Sample& c :
       {Sample{samples + "press.obj", "base", "platen"},
        Sample{samples + "crate.obj", "crate", "cargo_large"},
        Sample{DISMANTLE_TEST_DATA "/step_as1-oc-214/derived/as1-oc-214.glb", "", "plate_1"}}) {
    const std::string name = std::filesystem::path(c.file).stem().string();
    CAPTURE(name);
    Document doc;
    doc.path = c.file;
    doc.assembly = std::make_shared<Assembly>(loadAssembly(doc.path));
    PreprocessParams params;
    if (!c.fixed.empty()) params.fixed = {c.fixed};
    RecordingTaskContext ctx;
    doc.info = std::make_shared<StaticInfo>(preprocess(*doc.assembly, params, ctx, ""));
    doc.plan = std::make_unique<PlanSession>(doc.assembly, doc.info);
    ViewRequest request;
    request.view = "explosion";
    request.output = testOutput(name + "_explosion_apart.png");
    request.required = {c.required};
    request.width = W, request.height = H;
    const RenderReport report = renderViewToPng(request, doc);
    REQUIRE(report.solved);
    REQUIRE(report.steps >= 3);
    // The layout the picture shows (the one every view uses), and the camera it was drawn with.
    const ExplosionLayout layout = explosionOf(doc, report.camera.zUp);
    const PartitionTree& tree = doc.plan->planner().tree();
    const std::vector<SequenceStep>& seq = doc.plan->plan().sequence;
    // The picture shows that layout: each step's label sits where its partition is drawn.
    REQUIRE(report.labels.size() == seq.size());
    for (std::size_t i = 0; i < seq.size(); ++i) {
      Eigen::Vector2f centre;
      REQUIRE(
          report.camera.project(boxOf(*doc.assembly, tree, seq[i].partition, layout.partOffset).center().cast<float>(),
                                float(W), float(H), centre));
      CHECK((centre - Eigen::Vector2f(report.labels[i].anchorX, report.labels[i].anchorY)).norm() < 0.5f);
    }
    // The layout keeps them apart in the view's parallel projection and with every perspective
    // camera of its orientation that shows them all (explosion_screen.h), the render's among them.
    const OrbitCamera& perspective = report.camera;
    const OrbitCamera parallel = [&] {
      OrbitCamera c = perspective;
      c.orthographic = true;
      return c;
    }();
    for (const OrbitCamera* camera : {&parallel, &perspective}) {
      CAPTURE(camera->orthographic);
      // Where a partition is drawn, `back` its own offset: its start, as the guideline shows it.
      auto screen = [&](int x, bool back) {
        Aabb box = boxOf(*doc.assembly, tree, x, layout.partOffset);
        if (back) box = box.translated(-layout.partitionOffset.at(x));
        const auto b = camera->screenBox(box, float(W), float(H));
        REQUIRE(b);
        return *b;
      };
      int pairs = 0;
      for (std::size_t i = 0; i < seq.size(); ++i) {
        const int x = seq[i].partition;
        // Clear of where it started (its blur trail runs between the two).
        CHECK_MESSAGE(apart(screen(x, false), screen(x, true)), doc.plan->label(x) << " is drawn over its start");
        for (std::size_t j = i + 1; j < seq.size(); ++j) {
          const int y = seq[j].partition;
          if (nestedIn(tree, x, y) || nestedIn(tree, y, x)) continue;
          ++pairs;
          CHECK_MESSAGE(apart(screen(x, false), screen(y, false)),
                        doc.plan->label(x) << " and " << doc.plan->label(y) << " cover one another on screen");
        }
      }
      MESSAGE(name << std::string(camera->orthographic ? " (parallel)" : " (render camera)") << ": " << seq.size()
                   << " moved partitions, " << pairs << " pairs apart on screen");
      CHECK(pairs >= 3);
    }
  }
}
