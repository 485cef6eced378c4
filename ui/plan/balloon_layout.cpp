#include "ui/plan/balloon_layout.h"

#include <algorithm>
#include <cmath>
#include <optional>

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
// balloon placed; false when there is none. Places kStep apart, in square rings around (x, y),
// nearest ring first, until no further ring can hold a nearer one than found.
bool nearestFree(const FreeSpace& space, const std::vector<Eigen::Vector4f>& placed, float w, float h, float& x,
                 float& y) {
  // The steps from (x, y) that keep the balloon inside the image.
  const int ilo = int(std::ceil((w - x) / kStep)), ihi = int(std::floor((space.width() - w - x) / kStep));
  const int jlo = int(std::ceil((h - y) / kStep)), jhi = int(std::floor((space.height() - h - y) / kStep));
  if (ilo > ihi || jlo > jhi) return false;
  const int last = std::max({-ilo, ihi, -jlo, jhi});
  float best = 1e30f, bx = x, by = y;
  auto at = [&](int i, int j) {
    const float cx = x + float(i) * kStep, cy = y + float(j) * kStep;
    const float d = (cx - x) * (cx - x) + (cy - y) * (cy - y);
    if (d >= best) return;
    const Eigen::Vector4f b(cx - w, cy - h, cx + w, cy + h);
    if (space.free(b) && !overlapsAny(b, placed)) best = d, bx = cx, by = cy;
  };
  for (int r = 0; r <= last && float(r) * kStep * float(r) * kStep < best; ++r) {
    for (int j : {-r, r}) {  // the ring's top and bottom rows
      if (j >= jlo && j <= jhi)
        for (int i = std::max(-r, ilo); i <= std::min(r, ihi); ++i) at(i, j);
      if (r == 0) break;
    }
    for (int i : {-r, r}) {  // its sides, less their ends
      if (r > 0 && i >= ilo && i <= ihi)
        for (int j = std::max(-r + 1, jlo); j <= std::min(r - 1, jhi); ++j) at(i, j);
      if (r == 0) break;
    }
  }
  if (best == 1e30f) return false;
  x = bx, y = by;
  return true;
}

// No room anywhere: the image's margin on its side, over the drawing, the first column from the
// edge with room, as near y as the balloons there allow; false when the image is full.
bool atMargin(const std::vector<Eigen::Vector4f>& placed, bool left, float width, float height, float w, float h,
              float& x, float& y) {
  std::vector<Eigen::Vector4f> inColumn;
  for (float cx = left ? w : width - w; cx >= w && cx <= width - w; cx += (left ? 1.0f : -1.0f) * (2 * w + 4)) {
    inColumn.clear();  // the balloons that reach into this column: the only ones it can meet
    for (const Eigen::Vector4f& p : placed)
      if (p[0] < cx + w && cx - w < p[2]) inColumn.push_back(p);
    for (float d = 0; d <= height; d += kStep)
      for (float cy : {y + d, y - d})
        if (cy >= h && cy <= height - h && !overlapsAny(Eigen::Vector4f(cx - w, cy - h, cx + w, cy + h), inColumn)) {
          x = cx, y = cy;
          return true;
        }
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
  // before it; else the nearest such place; else at the margin (see the header). The grid of free
  // space is made only when a balloon needs a place (the workbench lays its balloons out every
  // frame), and a size that found no room rules out the search for any balloon as large: room
  // only shrinks as balloons are placed.
  std::optional<FreeSpace> space;
  std::vector<Eigen::Vector4f> placed;
  std::vector<Eigen::Vector2f> noRoom;  // half-sizes that found none
  for (int side = 0; side < 2; ++side)
    for (std::size_t i : columns[side]) {
      ScreenLabel& l = labels[i];
      const Eigen::Vector4f box = labelBox(l, l.x, l.y, charWidth, lineHeight);
      const float w = 0.5f * (box[2] - box[0]), h = 0.5f * (box[3] - box[1]);
      const bool inside = box[0] >= 0 && box[1] >= 0 && box[2] <= width && box[3] <= height;
      if (!inside || overlapsAny(box, drawn.parts) || overlapsAny(box, placed)) {
        l.y = std::clamp(l.y, h, std::max(h, height - h));
        if (!space) space.emplace(width, height, drawn.parts);
        const bool hopeless = std::any_of(noRoom.begin(), noRoom.end(), [&](const Eigen::Vector2f& s) {
          return w >= s.x() && h >= s.y();
        });
        if (hopeless || !nearestFree(*space, placed, w, h, l.x, l.y)) {
          if (!hopeless) noRoom.emplace_back(w, h);
          l.overParts = true;
          atMargin(placed, side == 0, width, height, w, h, l.x, l.y);  // else left where it is: the image is full
        }
      }
      placed.push_back(labelBox(l, l.x, l.y, charWidth, lineHeight));
    }
}

}  // namespace dismantle::ui
