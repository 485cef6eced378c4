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
    placeBalloons(labels, ShownRects{drawn, {drawn}}, W, H, charWidth, lineHeight);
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

namespace {

bool overlap(const Eigen::Vector4f& a, const Eigen::Vector4f& b) {
  return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

}  // namespace

TEST_CASE("balloons over a drawing that fills the view: inside the image, over no part where it leaves room") {
  // The drawing spans the whole view (a zoomed-in camera, a narrow picture): no column beside it.
  // Each balloon stays inside the image and apart from the others; one the layout put over the
  // drawing (overParts, at the image's margin) had nowhere else to go: no place inside the image,
  // clear of every part and of the other balloons, holds it even grown by a few pixels.
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> unit(0, 1);
  const float W = 400, H = 300, charWidth = 8, lineHeight = 15;
  int labelled = 0, inRoom = 0, overParts = 0, fullViews = 0;
  for (int it = 0; it < 60; ++it) {
    ShownRects drawn{{0, 0, W, H}, {}};
    const bool full = it % 4 == 0;  // every fourth: one part covers the view, no room at all
    fullViews += full;
    if (full) drawn.parts.push_back({-10, -10, W + 10, H + 10});
    for (int k = 0, n = 3 + int(rng() % 14); k < n; ++k) {
      const float x = unit(rng) * W, y = unit(rng) * H, w = 15 + 70 * unit(rng), h = 8 + 50 * unit(rng);
      drawn.parts.push_back({x - w, y - h, x + w, y + h});
    }
    std::vector<ScreenLabel> labels;
    for (int k = 0, n = 2 + int(rng() % 14); k < n; ++k) {
      const float x = unit(rng) * W, y = unit(rng) * H;
      labels.push_back({std::to_string(k + 1) + "  part" + std::string(rng() % 6, 'x'), x, y, x, y});
    }
    placeBalloons(labels, drawn, W, H, charWidth, lineHeight);
    std::vector<Eigen::Vector4f> boxes;
    for (const ScreenLabel& l : labels) boxes.push_back(labelBox(l, l.x, l.y, charWidth, lineHeight));
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const ScreenLabel& l = labels[i];
      const Eigen::Vector4f& b = boxes[i];
      ++labelled;
      CHECK_MESSAGE((b[0] >= 0 && b[1] >= 0 && b[2] <= W && b[3] <= H), l.text << " leaves the image (it " << it << ")");
      for (std::size_t j = 0; j < i; ++j) CHECK_MESSAGE(!overlap(b, boxes[j]), l.text << " covers " << labels[j].text);
      if (!l.overParts) {
        ++inRoom;
        for (const Eigen::Vector4f& p : drawn.parts) CHECK_MESSAGE(!overlap(b, p), l.text << " covers a part (it " << it << ")");
        continue;
      }
      ++overParts;
      // Nowhere else to go: every place (2 px apart) for it grown by 12 px covers a part or a
      // balloon (the layout's grid of free space is coarser than a pixel).
      const float w = 0.5f * (b[2] - b[0]) + 12, h = 0.5f * (b[3] - b[1]) + 12;
      bool room = false;
      for (float y = h; y <= H - h && !room; y += 2)
        for (float x = w; x <= W - w && !room; x += 2) {
          const Eigen::Vector4f c(x - w, y - h, x + w, y + h);
          bool taken = false;
          for (const Eigen::Vector4f& p : drawn.parts) taken = taken || overlap(c, p);
          for (std::size_t j = 0; j < boxes.size(); ++j) taken = taken || (j != i && overlap(c, boxes[j]));
          room = !taken;
        }
      CHECK_MESSAGE(!room, l.text << " is over the drawing where there was room (it " << it << ")");
      // At the image's margin on the side of what it names, or in the next column in from it.
      const bool left = l.anchorX < 0.5f * W;
      CHECK((left ? b[0] : W - b[2]) <= 2 * (b[2] - b[0]) + 8);
    }
  }
  MESSAGE(labelled << " balloons: " << inRoom << " in room the drawing left, " << overParts << " at the margin over it ("
                   << fullViews << " views with no room at all)");
  CHECK(inRoom > 100);
  CHECK(overParts > 30);
}
