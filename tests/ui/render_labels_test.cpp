// `render --labels` (issue 21 point 9): the step labels the workbench shows over its view — each
// step's number and partition name in a balloon beside the parts, spread so that none covers
// another, leader lines to what they name — drawn into the PNG with ImGui's font atlas, headless.
// On the press's explosion, in a wide picture and in a narrow one that the drawing fills from side
// to side: every step has its balloon inside the picture, no two balloons overlap, they stand on
// the background (beside the parts or where the exploded parts leave room, not over them), each
// balloon's pixels differ from the unlabelled picture and hold dark text, and nothing else
// changes but the leader lines.
#include <doctest/doctest.h>

#include <algorithm>
#include <memory>

#include "ui/workbench/offscreen_view.h"
#include "ui_test_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {

bool inside(const Eigen::Vector4f& r, float x, float y, float margin) {
  return x >= r[0] - margin && x <= r[2] + margin && y >= r[1] - margin && y <= r[3] + margin;
}

float distanceToSegment(float x, float y, float ax, float ay, float bx, float by) {
  const Eigen::Vector2f p(x, y), a(ax, ay), d = Eigen::Vector2f(bx, by) - a;
  const float t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0f, 1.0f) : 0.0f;
  return (p - a - t * d).norm();
}

bool differs(const Image& a, const Image& b, int x, int y, int tolerance) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])) > tolerance) return true;
  return false;
}

// As the background is on its row: its colour at the left edge, where nothing is drawn.
bool asBackground(const Image& im, int x, int y) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(im.pixel(x, y)[c]) - int(im.pixel(0, y)[c])) > 6) return false;
  return true;
}

}  // namespace

TEST_CASE("render --labels: every step's number and name in the picture, no two balloons overlapping") {
  Document doc;
  openPreprocessed(doc, DISMANTLE_SOURCE_DIR "/samples/press.obj", {"base"});
  // Beside the drawing where the picture has room, and a narrow one the drawing fills from side to
  // side, whose balloons go where the exploded parts leave room (balloon_layout.h).
  for (const auto& [W, H] : {std::pair{800, 500}, std::pair{220, 560}}) {
    CAPTURE(W);
    const std::string size = std::to_string(W) + "x" + std::to_string(H);
    ViewRequest plain;
    plain.view = "explosion";
    plain.required = {"platen"};
    plain.width = W, plain.height = H;
    plain.output = testOutput("press_explosion_unlabelled_" + size + ".png");
    ViewRequest labelled = plain;
    labelled.labels = true;
    labelled.output = testOutput(W == 800 ? "press_explosion_labels.png" : "press_explosion_labels_" + size + ".png");
    const RenderReport a = renderViewToPng(plain, doc), b = renderViewToPng(labelled, doc);
    REQUIRE(b.solved);
    REQUIRE(b.steps >= 5);
    CHECK(a.labelRects.empty());  // without the flag nothing is drawn
    const Image before = loadPng(plain.output), after = loadPng(labelled.output);
    REQUIRE(before.width == W);
    REQUIRE(after.width == W);
    REQUIRE(b.labels.size() == b.steps);
    REQUIRE(b.labelRects.size() == b.labels.size());
    int moved = 0, over = 0;
    for (std::size_t i = 0; i < b.labels.size(); ++i) {
      const ScreenLabel& l = b.labels[i];
      CAPTURE(l.text);
      // "k  name", as the workbench shows them.
      const std::string number = std::to_string(i + 1) + "  ";
      CHECK(l.text.rfind(number, 0) == 0);
      CHECK(l.text.size() > number.size());
      moved += l.y != l.anchorY;
      const Eigen::Vector4f& r = b.labelRects[i];
      CHECK((r[0] >= 0 && r[1] >= 0 && r[2] <= W && r[3] <= H));  // inside the picture
      over += l.overParts;
      for (std::size_t j = i + 1; j < b.labelRects.size(); ++j) {
        const Eigen::Vector4f& o = b.labelRects[j];
        CHECK_MESSAGE((r[2] <= o[0] || o[2] <= r[0] || r[3] <= o[1] || o[3] <= r[1]),
                      l.text << " overlaps " << b.labels[j].text);
      }
      // The balloon is drawn: most of its pixels changed, some are its dark red text.
      int changed = 0, text = 0, all = 0, background = 0;
      for (int y = int(r[1]) + 1; y < int(r[3]) - 1; ++y)
        for (int x = int(r[0]) + 1; x < int(r[2]) - 1; ++x) {
          if (x < 0 || y < 0 || x >= W || y >= H) continue;
          ++all;
          changed += differs(before, after, x, y, 30);
          background += asBackground(before, x, y);
          // Text only where the text goes (the balloon less its padding: not its red rim).
          if (x < r[0] + 6 || x > r[2] - 6 || y < r[1] + 2.5f || y > r[3] - 2.5f) continue;
          const std::uint8_t* p = after.pixel(x, y);
          text += p[0] > 70 && p[0] < 200 && p[1] < 110 && p[2] < 110 && p[0] > p[1] + 50;
        }
      REQUIRE(all > 0);
      CHECK(double(changed) / all > 0.5);
      // Beside the parts: the picture had nothing there (unless it had no room for it anywhere).
      if (!l.overParts) CHECK(double(background) / all > 0.9);
      CHECK(text > int(l.text.size()) * 2);
    }
    MESSAGE(size << ": " << b.labels.size() << " labels, " << moved << " moved off what they name (with a leader line), "
                 << over << " over the drawing for want of room");
    // Nothing else changes: pixels away from every balloon and leader line are as they were.
    int away = 0, changedAway = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        bool near = false;
        for (std::size_t i = 0; i < b.labels.size() && !near; ++i) {
          const ScreenLabel& l = b.labels[i];
          near = inside(b.labelRects[i], float(x), float(y), 2) ||
                 distanceToSegment(float(x), float(y), l.anchorX, l.anchorY, l.x, l.y) < 4;
        }
        if (near) continue;
        ++away;
        changedAway += differs(before, after, x, y, 2);
      }
    CHECK(away > W * H / 2);
    CHECK(changedAway == 0);
  }
}
