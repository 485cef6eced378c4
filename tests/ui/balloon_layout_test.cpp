// Balloons beside what is drawn (balloon_layout.h, issue 21 point 9): each label goes to the column
// on its side of the drawing, outside it where the view has room, none overlapping another, and in
// each column in the order of what they name, so that leader lines do not cross.
#include <doctest/doctest.h>

#include <random>

#include "ui/plan/balloon_layout.h"

using namespace dismantle::ui;

TEST_CASE("balloons stand in columns beside the drawing, apart, in the order of what they name") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> unit(0, 1);
  const float W = 1000, H = 700, charWidth = 8, lineHeight = 15;
  const Eigen::Vector4f drawn(350, 80, 650, 620);
  int placed = 0;
  for (int it = 0; it < 50; ++it) {
    std::vector<ScreenLabel> labels;
    const int n = 2 + int(rng() % 18);
    for (int k = 0; k < n; ++k) {
      const float x = drawn[0] + unit(rng) * (drawn[2] - drawn[0]), y = drawn[1] + unit(rng) * (drawn[3] - drawn[1]);
      labels.push_back({std::to_string(k + 1) + "  part_" + std::string(rng() % 12, 'x'), x, y, x, y});
    }
    const std::vector<ScreenLabel> before = labels;
    placeBalloons(labels, drawn, W, H, charWidth, lineHeight);
    placed += n;
    auto halfWidth = [&](const ScreenLabel& l) { return 0.5f * (float(l.text.size()) * charWidth + 14.0f); };
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const ScreenLabel& l = labels[i];
      CHECK(l.anchorX == before[i].anchorX);  // each still names what it named
      CHECK(l.anchorY == before[i].anchorY);
      const bool left = l.anchorX < 0.5f * (drawn[0] + drawn[2]);
      // Beside the drawing, on its side (there is room for the longest label on both sides).
      if (left) CHECK(l.x + halfWidth(l) <= drawn[0]);
      else CHECK(l.x - halfWidth(l) >= drawn[2]);
      CHECK(l.y <= H);
      for (std::size_t j = 0; j < i; ++j) {
        const ScreenLabel& o = labels[j];
        const bool apartX = std::abs(l.x - o.x) >= halfWidth(l) + halfWidth(o);
        const bool apartY = std::abs(l.y - o.y) >= lineHeight + 4 - 1e-3f;
        CHECK_MESSAGE((apartX || apartY), l.text << " overlaps " << o.text << " (it " << it << ")");
        // Same column: the higher anchor has the higher balloon, so their leaders do not cross.
        const bool sameSide = (o.anchorX < 0.5f * (drawn[0] + drawn[2])) == left;
        if (sameSide && o.anchorY != l.anchorY) CHECK((o.anchorY < l.anchorY) == (o.y < l.y));
      }
    }
  }
  CHECK(placed > 200);
}
