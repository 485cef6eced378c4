#include "ui/plan/balloon_layout.h"

#include <algorithm>

#include "ui/plan/free_space.h"

namespace dismantle::ui {

std::optional<ShownRects> shownRects(const Assembly& as, const std::vector<PartAppearance>& look,
                                     const OrbitCamera& camera, float width, float height) {
  ShownRects out;
  bool any = false;
  for (int p = 0; p < int(as.parts.size()) && std::size_t(p) < look.size(); ++p) {
    const PartAppearance& a = look[std::size_t(p)];
    if (!a.visible) continue;
    // A displaced part from where it started, which its blur trail and guideline join to where
    // it is drawn: the rectangle around both holds them.
    Aabb box = as.partBox(p);
    box.extend(box.translated(a.displacement.cast<double>()));
    const auto r = camera.screenBox(box, width, height);
    if (!r) continue;
    if (!any) out.all = *r;
    out.all << std::min(out.all[0], (*r)[0]), std::min(out.all[1], (*r)[1]), std::max(out.all[2], (*r)[2]),
        std::max(out.all[3], (*r)[3]);
    any = true;
    out.parts.push_back(*r);
  }
  if (!any) return std::nullopt;
  return out;
}

namespace {

constexpr float kStep = 4.0f;  // pixels between the places tried for a balloon that needs one

// The place nearest (x, y) for a balloon of half-size (w, h) inside the image, over no part and no
// balloon placed; false when there is none.
bool nearestFree(const FreeSpace& space, const std::vector<Eigen::Vector4f>& placed, float w, float h, float& x,
                 float& y) {
  float best = 1e30f, bx = x, by = y;
  for (float cy = h; cy <= space.height() - h; cy += kStep)
    for (float cx = w; cx <= space.width() - w; cx += kStep) {
      const float d = (cx - x) * (cx - x) + (cy - y) * (cy - y);
      if (d >= best) continue;
      const Eigen::Vector4f b(cx - w, cy - h, cx + w, cy + h);
      if (space.free(b) && !overlapsAny(b, placed)) best = d, bx = cx, by = cy;
    }
  if (best == 1e30f) return false;
  x = bx, y = by;
  return true;
}

// No room anywhere: the image's margin on its side, over the drawing, the first column from the
// edge with room, as near y as the balloons there allow; false when the image is full.
bool atMargin(const std::vector<Eigen::Vector4f>& placed, bool left, float width, float height, float w, float h,
              float& x, float& y) {
  for (float cx = left ? w : width - w; cx >= w && cx <= width - w; cx += (left ? 1.0f : -1.0f) * (2 * w + 4))
    for (float d = 0; d <= height; d += kStep)
      for (float cy : {y + d, y - d})
        if (cy >= h && cy <= height - h && !overlapsAny(Eigen::Vector4f(cx - w, cy - h, cx + w, cy + h), placed)) {
          x = cx, y = cy;
          return true;
        }
  return false;
}

}  // namespace

void placeBalloons(std::vector<ScreenLabel>& labels, const ShownRects& drawn, float width, float height,
                   float charWidth, float lineHeight) {
  constexpr float kGap = 18.0f;  // between what is drawn and a column, for the leader to show
  const Eigen::Vector4f& all = drawn.all;
  const float middle = 0.5f * (all[0] + all[2]), pitch = lineHeight + 6, half = 0.5f * lineHeight + 2;
  std::vector<std::size_t> columns[2];
  for (std::size_t i = 0; i < labels.size(); ++i) {
    ScreenLabel& l = labels[i];
    const float w = labelBox(l, 0, 0, charWidth, lineHeight)[2];  // its half width
    const float lo = w + 2, hi = std::max(lo, width - w - 2);
    const bool left = l.anchorX < middle;
    l.x = std::clamp(left ? all[0] - kGap - w : all[2] + kGap + w, lo, hi);
    l.overParts = false;
    columns[left ? 0 : 1].push_back(i);
  }
  // Down each column in the order of what they name, each at its height or just below the one
  // above, then back up from the bottom edge: the leader lines keep their order and do not cross.
  for (std::vector<std::size_t>& c : columns) {
    std::stable_sort(c.begin(), c.end(), [&](std::size_t a, std::size_t b) { return labels[a].anchorY < labels[b].anchorY; });
    float y = -1e30f;
    for (std::size_t i : c) y = labels[i].y = std::max(labels[i].anchorY, y + pitch);
    y = height - half;
    for (auto it = c.rbegin(); it != c.rend(); ++it) y = labels[*it].y = std::min(labels[*it].y, y), y -= pitch;
  }
  // Then each where its column put it, if that is inside, over no part and no balloon placed
  // before it; else the nearest such place; else at the margin (see the header).
  const FreeSpace space(width, height, drawn.parts);
  std::vector<Eigen::Vector4f> placed;
  for (int side = 0; side < 2; ++side)
    for (std::size_t i : columns[side]) {
      ScreenLabel& l = labels[i];
      const Eigen::Vector4f box = labelBox(l, l.x, l.y, charWidth, lineHeight);
      const float w = 0.5f * (box[2] - box[0]), h = 0.5f * (box[3] - box[1]);
      if (!space.free(box) || overlapsAny(box, placed)) {
        l.y = std::clamp(l.y, h, std::max(h, height - h));
        if (!nearestFree(space, placed, w, h, l.x, l.y)) {
          l.overParts = true;
          atMargin(placed, side == 0, width, height, w, h, l.x, l.y);  // else left where it is: the image is full
        }
      }
      placed.push_back(labelBox(l, l.x, l.y, charWidth, lineHeight));
    }
}

}  // namespace dismantle::ui
