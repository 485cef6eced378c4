// The instructions' pictures carry their labels (issue 21 point 9's leftovers): the overview's and
// each phase's balloons are drawn into the PNG by `render --labels`'s one balloon layout
// (balloon_layout.h), not laid over it as HTML text. Each picture is the labelled render of its
// view pixel for pixel, differs from the unlabelled one inside its balloons, and instructions.json
// gives each balloon where that render placed it; the page has no text labels of its own.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "run_util.h"
#include "ui/workbench/instructions.h"
#include "ui/workbench/offscreen_view.h"
#include "ui_test_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {

int differingPixels(const Image& a, const Image& b, const Eigen::Vector4f& r) {
  int n = 0;
  for (int y = std::max(0, int(r[1])); y < std::min(a.height, int(r[3])); ++y)
    for (int x = std::max(0, int(r[0])); x < std::min(a.width, int(r[2])); ++x)
      for (int c = 0; c < 3; ++c)
        if (a.pixel(x, y)[c] != b.pixel(x, y)[c]) {
          ++n;
          break;
        }
  return n;
}

}  // namespace

TEST_CASE("the instructions' pictures hold their balloons, drawn by render --labels's layout") {
  Document doc;
  openPreprocessed(doc, DISMANTLE_SOURCE_DIR "/samples/press.obj", {"base"});
  InstructionsRequest req;
  req.dir = testOutput("instructions_balloons");
  req.required = {"platen"};
  req.width = 640, req.height = 420;
  const InstructionsReport written = writeInstructions(req, doc);
  REQUIRE(written.solved);
  const nlohmann::json j = nlohmann::json::parse(readText(req.dir + "/instructions.json"));
  const std::string html = readText(req.dir + "/index.html");
  CHECK(html.find("class=\"label\"") == std::string::npos);  // no text laid over the pictures

  // Each picture and its labels: the overview (the explosion) and every phase.
  struct Shot {
    std::string view, image, style;
    nlohmann::json labels;
  };
  std::vector<Shot> shots{{"explosion", j["overview"], "", j["overview_labels"]}};
  for (const auto& ph : j["phases"]) shots.push_back({"phase:" + std::to_string(ph["index"].get<int>()), ph["image"], "transparent", ph["labels"]});
  int balloons = 0;
  for (const Shot& s : shots) {
    CAPTURE(s.view);
    ViewRequest v;
    v.view = s.view;
    if (!s.style.empty()) v.style = s.style;
    v.width = req.width, v.height = req.height;
    v.labels = true;
    v.output = testOutput("instructions_balloons_again.png");
    const RenderReport labelled = renderViewToPng(v, doc);
    v.labels = false;
    v.output = testOutput("instructions_balloons_plain.png");
    renderViewToPng(v, doc);
    const Image page = loadPng(req.dir + "/" + s.image), again = loadPng(testOutput("instructions_balloons_again.png")),
                plain = loadPng(v.output);
    REQUIRE(page.width == req.width);
    CHECK(differingPixels(page, again, Eigen::Vector4f(0, 0, float(req.width), float(req.height))) == 0);
    REQUIRE(s.labels.size() == labelled.labels.size());
    REQUIRE(labelled.labelRects.size() == labelled.labels.size());
    REQUIRE(!s.labels.empty());
    for (std::size_t k = 0; k < labelled.labels.size(); ++k) {
      const ScreenLabel& l = labelled.labels[k];
      const Eigen::Vector4f& r = labelled.labelRects[k];
      CHECK(s.labels[k]["text"] == l.text);
      CHECK(s.labels[k]["x"].get<float>() == doctest::Approx(l.x));
      CHECK(s.labels[k]["y"].get<float>() == doctest::Approx(l.y));
      for (int c = 0; c < 4; ++c) CHECK(s.labels[k]["box"][c].get<float>() == doctest::Approx(r[c]));
      // The balloon is in the picture: most of its pixels differ from the unlabelled one.
      const float area = (r[2] - r[0]) * (r[3] - r[1]);
      CHECK(differingPixels(page, plain, r) > 0.5f * area);
      ++balloons;
    }
  }
  MESSAGE(shots.size() << " pictures, " << balloons << " balloons, each drawn into its picture");
  CHECK(shots.size() >= 3);
}
