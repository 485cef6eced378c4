// Issue 21, point 2: a part inside others can be seen — hide, isolate and show all, a section
// plane and the orthographic projection change what is drawn and picked as a CAD user expects,
// and none of them changes the problem.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "ui/render/gl_context.h"
#include "ui/render/png_writer.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {
const std::string kVise = DISMANTLE_TEST_DATA "/iv_vise/derived/vise.obj";

// Per sampled pixel of the view, the part the ID buffer finds there (−1: background).
std::vector<int> pickGrid(Workbench& wb, int w, int h) {
  std::vector<int> ids;
  for (int y = 3; y < h; y += 7)
    for (int x = 3; x < w; x += 7) {
      const auto hit = wb.scene().pick(wb.camera(), w, h, x, y);
      ids.push_back(hit ? *hit : -1);
    }
  return ids;
}

int count(const std::vector<int>& ids, int part) { return int(std::count(ids.begin(), ids.end(), part)); }

std::vector<std::string> names(const nlohmann::json& j) { return j.get<std::vector<std::string>>(); }

// A workbench with the vise open, in a cache of its own; not preprocessed (only the view matters).
struct ViseOpen {
  std::unique_ptr<GlContext> context;
  Workbench wb;
  explicit ViseOpen(const std::string& cache)
      : context((freshCache(cache), createHeadlessContext(900, 600))), wb(*context, "") {
    wb.setAutoPreprocess(false);
    wb.openFile(kVise);
    frameUntilIdle(wb);
    REQUIRE(wb.document().hasModel());
  }
};

}  // namespace

TEST_CASE("hide, isolate and show all change what is drawn and picked") {
  ViseOpen open("cache_visibility");
  Workbench& wb = open.wb;
  const Image all = settledView(wb);
  const int w = all.width, h = all.height;
  const std::vector<int> before = pickGrid(wb, w, h);
  // The part covering most of the view, and one it hides partly.
  int big = 0;
  for (int p = 0; p < wb.document().partCount(); ++p)
    if (count(before, p) > count(before, big)) big = p;
  REQUIRE(count(before, big) > 50);
  const std::string bigName = wb.document().partName(big);

  wb.selectPart(big, false);
  REQUIRE(wb.runShortcut("H"));  // hide the selection
  const Image hidden = settledView(wb);
  writePng(testOutput("visibility_hidden.png"), hidden);
  const std::vector<int> afterHide = pickGrid(wb, w, h);
  CHECK(count(afterHide, big) == 0);  // not drawn, not picked
  CHECK(wb.selection().empty());      // a hidden part leaves the selection
  CHECK(fractionDifferent(all, hidden, 10) > 0.02);
  int revealed = 0;  // pixels where the hidden part was and another part now shows
  for (std::size_t k = 0; k < before.size(); ++k) revealed += before[k] == big && afterHide[k] >= 0;
  MESSAGE("pixels of " << bigName << " now showing another part: " << revealed);
  CHECK(revealed > 0);
  auto state = nlohmann::json::parse(wb.stateJson());
  CHECK(names(state["hidden_parts"]) == std::vector<std::string>{bigName});

  // Isolate one part: it alone is drawn.
  int other = big == 0 ? 1 : 0;
  for (int p = 0; p < wb.document().partCount(); ++p)
    if (p != big && count(before, p) > count(before, other)) other = p;
  wb.isolateParts({other});
  writePng(testOutput("visibility_isolated.png"), settledView(wb));
  const std::vector<int> isolated = pickGrid(wb, w, h);
  for (int id : isolated) CHECK((id == -1 || id == other));
  CHECK(count(isolated, other) >= count(before, other));
  state = nlohmann::json::parse(wb.stateJson());
  CHECK(names(state["shown_parts"]) == std::vector<std::string>{wb.document().partName(other)});
  CHECK(int(state["hidden_parts"].size()) == wb.document().partCount() - 1);

  REQUIRE(wb.runShortcut("Alt+H"));  // show all: the first picture again
  CHECK(fractionDifferent(all, settledView(wb), 2) < 0.001);
  CHECK(pickGrid(wb, w, h) == before);
  CHECK(nlohmann::json::parse(wb.stateJson())["hidden_parts"].empty());
}

TEST_CASE("a section plane cuts the parts away on one side, for the eye and for clicks") {
  ViseOpen open("cache_section");
  Workbench& wb = open.wb;
  wb.setViewPreset(ViewPreset::Front);
  const Image whole = settledView(wb);
  const int w = whole.width, h = whole.height;
  const std::vector<int> before = pickGrid(wb, w, h);
  const Aabb box = wb.document().assembly->bbox;
  for (int axis = 0; axis < 3; ++axis)
    for (bool flip : {false, true}) {
      CAPTURE(axis);
      CAPTURE(flip);
      Workbench::Section s;
      s.axis = axis;
      s.position = 0.5;
      s.flip = flip;
      wb.setSection(s);
      const Image cut = settledView(wb);
      if (axis == 0 && !flip) writePng(testOutput("section_x.png"), cut);
      // Every picked point lies on the kept side of the plane: its part reaches there.
      const double c = 0.5 * (box.lo[axis] + box.hi[axis]);
      int picked = 0;
      for (int y = 3; y < h; y += 7)
        for (int x = 3; x < w; x += 7) {
          const auto hit = wb.scene().pick(wb.camera(), w, h, x, y);
          if (!hit) continue;
          ++picked;
          const Aabb pb = wb.document().assembly->partBox(*hit);
          CHECK((flip ? pb.lo[axis] <= c + 1e-6 * box.diagonal() : pb.hi[axis] >= c - 1e-6 * box.diagonal()));
        }
      CHECK(picked > 0);
      CHECK(fractionDifferent(whole, cut, 10) > 0.01);
      const auto state = nlohmann::json::parse(wb.stateJson());
      CHECK(state["section"]["axis"] == std::string(1, char('x' + axis)));
      CHECK(state["section"]["flip"] == flip);
    }
  wb.setSection(Workbench::Section{});  // off: everything back
  CHECK(fractionDifferent(whole, settledView(wb), 2) < 0.001);
  CHECK(pickGrid(wb, w, h) == before);
  CHECK(nlohmann::json::parse(wb.stateJson())["section"].is_null());
}

TEST_CASE("the orthographic projection draws parallel lines parallel and keeps the size at the target") {
  // The projection matrix itself: points at the target's depth land where perspective puts them;
  // a point nearer the eye is not magnified.
  OrbitCamera cam;
  cam.distance = 10;
  cam.sceneRadius = 2;
  cam.setPreset(ViewPreset::Front);
  const Eigen::Vector3f atTarget = cam.target + 1.5f * cam.right();
  const Eigen::Vector3f nearer = atTarget - 3.0f * cam.forward();
  Eigen::Vector2f persp, perspNear, ortho, orthoNear;
  REQUIRE(cam.project(atTarget, 800, 600, persp));
  REQUIRE(cam.project(nearer, 800, 600, perspNear));
  cam.orthographic = true;
  REQUIRE(cam.project(atTarget, 800, 600, ortho));
  REQUIRE(cam.project(nearer, 800, 600, orthoNear));
  CHECK(ortho.x() == doctest::Approx(persp.x()).epsilon(1e-4));
  CHECK(ortho.y() == doctest::Approx(persp.y()).epsilon(1e-4));
  CHECK(orthoNear.x() == doctest::Approx(ortho.x()).epsilon(1e-4));  // depth does not move it
  CHECK(perspNear.x() > persp.x() + 10);                             // perspective magnifies it

  ViseOpen open("cache_ortho");
  Workbench& wb = open.wb;
  wb.setViewPreset(ViewPreset::Front);
  const Image perspective = settledView(wb);
  REQUIRE(wb.runShortcut("P"));
  CHECK(wb.orthographic());
  const Image orthographic = settledView(wb);
  writePng(testOutput("ortho_front.png"), orthographic);
  CHECK(fractionDifferent(perspective, orthographic, 10) > 0.01);
  CHECK(nlohmann::json::parse(wb.stateJson())["projection"] == "orthographic");
  // A click still finds the part drawn under the cursor.
  const int w = orthographic.width, h = orthographic.height;
  int hits = 0;
  for (int y = 3; y < h; y += 9)
    for (int x = 3; x < w; x += 9) hits += wb.scene().pick(wb.camera(), w, h, x, y).has_value();
  CHECK(hits > 50);
  // Opening another model keeps the user's choice of projection.
  wb.openFile(kVise);
  frameUntilIdle(wb);
  CHECK(wb.orthographic());
  REQUIRE(wb.runShortcut("P"));
  CHECK_FALSE(wb.orthographic());
}

TEST_CASE("step labels number and name the plan's partitions where they are drawn, exploded or not") {
  freshCache("cache_labels");
  auto context = createHeadlessContext(1000, 700);
  Workbench wb(*context, "");
  openSample(wb, "crate", "crate");  // small: the sanitizer pass of CI runs this too
  wb.setRequired({part(wb, "cargo_large")}, true);
  frameUntilIdle(wb);
  REQUIRE(wb.planSession());
  const std::size_t steps = wb.planSession()->plan().sequence.size();
  REQUIRE(steps >= 3);
  CHECK(nlohmann::json::parse(wb.stateJson())["labels"].empty());  // off by default
  REQUIRE(wb.runShortcut("L"));
  const Image plain = settledView(wb);
  const auto here = nlohmann::json::parse(wb.stateJson())["labels"];
  REQUIRE(here.size() == steps);
  CHECK(here[0]["text"].get<std::string>().rfind("1  ", 0) == 0);
  const auto view = nlohmann::json::parse(wb.stateJson())["viewport"];
  for (const auto& l : here) {
    CHECK(l["x"].get<double>() >= 0);
    CHECK(l["x"].get<double>() <= view[2].get<double>());
  }
  bool named = false;
  for (const auto& l : here) named |= l["text"].get<std::string>().find("cargo_large") != std::string::npos;
  CHECK(named);
  wb.setExplosion(true);
  const Image exploded = settledView(wb);
  writePng(testOutput("labels_exploded.png"), exploded);
  const auto there = nlohmann::json::parse(wb.stateJson())["labels"];
  REQUIRE(there.size() == steps);
  int moved = 0;  // the exploded partitions' labels follow them
  for (std::size_t k = 0; k < steps; ++k)
    moved += std::abs(there[k]["y"].get<double>() - here[k]["y"].get<double>()) > 5 ||
             std::abs(there[k]["x"].get<double>() - here[k]["x"].get<double>()) > 5;
  CHECK(moved > 0);
  REQUIRE(wb.runShortcut("L"));
  settledView(wb);
  CHECK(nlohmann::json::parse(wb.stateJson())["labels"].empty());
}

TEST_CASE("labels are spread so that none overlaps another, each keeping what it names") {
  std::vector<ScreenLabel> labels;
  for (int k = 0; k < 12; ++k)  // twelve labels piled on three spots
    labels.push_back({"label " + std::to_string(k), 100.0f + 5.0f * float(k % 3), 200.0f, 100.0f + 5.0f * float(k % 3),
                      200.0f});
  spreadLabels(labels, 7.0f, 14.0f);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    CHECK(labels[i].anchorY == 200.0f);
    for (std::size_t j = 0; j < i; ++j) {
      const float wi = 0.5f * (7.0f * float(labels[i].text.size()) + 14.0f);
      const float wj = 0.5f * (7.0f * float(labels[j].text.size()) + 14.0f);
      const bool apartX = std::abs(labels[i].x - labels[j].x) >= wi + wj;
      const bool apartY = std::abs(labels[i].y - labels[j].y) >= 14.0f + 4.0f - 1e-3f;
      CHECK((apartX || apartY));
    }
  }
  CHECK(labels[0].y == 200.0f);  // the first keeps its place
}
