// The explosion `render --view explosion` draws (issue 21 point 9: the press's platen drawn inside
// the crosshead, the crate's cargo boxes a hairline apart): the picture shows explosionOf's layout
// (each step's label where that layout puts its partition), and no two moved partitions (neither
// nested in the other) cover one another on screen, nor does one cover where it started: in the
// view's parallel projection and with the perspective render camera itself (explosion_screen.h),
// on the press, the crate and AS1 (its plate under six nuts, which the perspective brought
// together when the layout kept them apart only in the parallel projection); in the iso view and,
// laid out for each (issue 21 point 9's leftovers), the front, top and left presets and views
// 3 and 4 times as wide as tall.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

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

namespace {

struct View {
  std::string camera;
  ViewPreset preset;
  int width, height;
};

// Partitions no travel gets clear in the view (their last leg nearly along the line of sight, so
// the depth-grown margin outruns their motion across the screen: explosion_screen.h), and those
// they carry.
std::vector<int> unclearable(Document& doc, const ExplosionView& v) {
  const Planner& planner = doc.plan->planner();
  const PlanResult& plan = doc.plan->plan();
  std::vector<int> out;
  for (const SequenceStep& s : plan.sequence) {
    const std::vector<Vec3> path = s.action.path(doc.plan->info().delta);
    const Vec3 w = screenMotion(path.empty() ? Vec3::UnitZ() : path.back().normalized(), v);
    if (std::abs(w.x()) <= 1.01 * v.spreadX * std::abs(w.z()) && std::abs(w.y()) <= 1.01 * v.spreadY * std::abs(w.z()))
      out.push_back(s.partition);
  }
  for (const SequenceStep& s : plan.sequence)
    for (std::size_t k = 0, n = out.size(); k < n; ++k)
      if (s.partition != out[k] && nestedIn(planner.tree(), s.partition, out[k])) out.push_back(s.partition);
  return out;
}

}  // namespace

TEST_CASE("render --view explosion: the moved partitions of the press, the crate and AS1 are apart on screen in every view") {
  const std::string samples = DISMANTLE_SOURCE_DIR "/samples/";
  for (const Sample& c :
       {Sample{samples + "press.obj", "base", "platen"},
        Sample{samples + "crate.obj", "crate", "cargo_large"},
        Sample{DISMANTLE_TEST_DATA "/step_as1-oc-214/derived/as1-oc-214.glb", "", "plate_1"}}) {
    const std::string name = std::filesystem::path(c.file).stem().string();
    CAPTURE(name);
    Document doc;
    openPreprocessed(doc, c.file, c.fixed.empty() ? std::vector<std::string>{} : std::vector<std::string>{c.fixed});
    for (const View& view : {View{"iso", ViewPreset::Iso, 640, 400}, View{"front", ViewPreset::Front, 1280, 320},
                             View{"top", ViewPreset::Top, 640, 400}, View{"left", ViewPreset::Left, 900, 300}}) {
      const int W = view.width, H = view.height;
      CAPTURE(view.camera);
      ViewRequest request;
      request.view = "explosion";
      request.camera = view.camera;
      request.output = testOutput(name + "_explosion_apart_" + view.camera + ".png");
      request.required = {c.required};
      request.width = W, request.height = H;
      const RenderReport report = renderViewToPng(request, doc);
      REQUIRE(report.solved);
      REQUIRE(report.steps >= 3);
      // The layout the picture shows (the one every view of this preset and width uses), and the
      // camera it was drawn with.
      const ExplosionFor laidOutFor{report.camera.zUp, view.preset, float(W) / float(H)};
      const ExplosionLayout layout = explosionOf(doc, laidOutFor);
      const std::vector<int> skip = unclearable(doc, *explosionParams(laidOutFor).view);
      auto skipped = [&](int x) { return std::find(skip.begin(), skip.end(), x) != skip.end(); };
      const PartitionTree& tree = doc.plan->planner().tree();
      const std::vector<SequenceStep>& seq = doc.plan->plan().sequence;
      // The picture shows that layout: each step's label sits where its partition is drawn.
      REQUIRE(report.labels.size() == seq.size());
      for (std::size_t i = 0; i < seq.size(); ++i) {
        Eigen::Vector2f centre;
        REQUIRE(report.camera.project(
            boxOf(*doc.assembly, tree, seq[i].partition, layout.partOffset).center().cast<float>(), float(W), float(H),
            centre));
        CHECK((centre - Eigen::Vector2f(report.labels[i].anchorX, report.labels[i].anchorY)).norm() < 0.5f);
      }
      // The layout keeps them apart in the view's parallel projection and with every perspective
      // camera of its orientation that shows them all (explosion_screen.h), the render's among them.
      const OrbitCamera& perspective = report.camera;
      const OrbitCamera parallel = [&] {
        OrbitCamera o = perspective;
        o.orthographic = true;
        return o;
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
          if (skipped(x)) continue;
          // Clear of where it started (its blur trail runs between the two).
          CHECK_MESSAGE(apart(screen(x, false), screen(x, true)), doc.plan->label(x) << " is drawn over its start");
          for (std::size_t j = i + 1; j < seq.size(); ++j) {
            const int y = seq[j].partition;
            if (skipped(y) || nestedIn(tree, x, y) || nestedIn(tree, y, x)) continue;
            ++pairs;
            CHECK_MESSAGE(apart(screen(x, false), screen(y, false)),
                          doc.plan->label(x) << " and " << doc.plan->label(y) << " cover one another on screen");
          }
        }
        MESSAGE(name << " " << view.camera << " " << W << "x" << H
                     << std::string(camera->orthographic ? " (parallel)" : " (render camera)") << ": " << seq.size()
                     << " moved partitions, " << skip.size() << " leaving along the line of sight, " << pairs
                     << " pairs apart on screen");
        // The samples' parts mostly leave upwards, along a top view's line of sight: no travel
        // along their removal paths gets them apart there (the pairs that can be are).
        if (view.preset != ViewPreset::Top) CHECK(pairs >= 3);
      }
    }
  }
}
