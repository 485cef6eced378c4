#include "engine/plan/explosion_screen.h"

namespace dismantle {

Aabb screenRect(const Aabb& box, const ExplosionView& view) {
  if (box.empty()) return box;
  const Vec3 c = box.center(), h = 0.5 * (box.hi - box.lo);
  // The projected corners' extent: the half-size along an axis a is sum_k |a_k| h_k.
  const double hx = view.right.cwiseAbs().dot(h), hy = view.up.cwiseAbs().dot(h);
  const double x = view.right.dot(c), y = view.up.dot(c);
  return Aabb{Vec3(x - hx, y - hy, 0), Vec3(x + hx, y + hy, 1)};
}

Vec3 screenMotion(const Vec3& u, const ExplosionView& view) { return Vec3(view.right.dot(u), view.up.dot(u), 0); }

void ScreenRecord::select(const std::vector<int>& parts) {
  ++round_;
  marked_.clear();
  for (int q : parts)
    for (int r : recordsOfPart_[std::size_t(q)])
      if (mark_[std::size_t(r)] != round_) {
        mark_[std::size_t(r)] = round_;
        marked_.push_back(r);
      }
}

void ScreenRecord::blockedTravel(const Aabb& box, const Aabb& start, const Vec3& u, double gap, double limit,
                                 std::vector<TravelInterval>& out) const {
  if (box.empty()) return;
  const Aabb rect = screenRect(box, view_);
  const Vec3 w = screenMotion(u, view_);
  const Vec3 g(gap, gap, 0);
  // What the rectangle sweeps over travel 0..limit: records outside it cannot matter (a cheap
  // rejection: the loop is over every record, so the layout is quadratic in the partitions).
  Aabb swept = rect;
  swept.extend(rect.translated(limit * w));
  auto block = [&](const Aabb& other) {
    const Aabb o{other.lo - g, other.hi + g};
    if (!(swept.lo.x() < o.hi.x() && o.lo.x() < swept.hi.x() && swept.lo.y() < o.hi.y() && o.lo.y() < swept.hi.y()))
      return;
    const TravelInterval iv = overlapInterval(rect, w, o);
    if (iv.first < iv.second && iv.second > 0 && iv.second <= limit) out.push_back(iv);
  };
  block(screenRect(start, view_));
  for (std::size_t r = 0; r < rects_.size(); ++r)
    if (mark_[r] != round_) block(rects_[r]);
}

void ScreenRecord::place(const std::vector<int>& parts, const Aabb& shown) {
  // The records nested in it are inside its own from now on (they move with it): it stands for them.
  for (int r : marked_) rects_[std::size_t(r)] = Aabb{};
  const int r = int(rects_.size());
  rects_.push_back(screenRect(shown, view_));
  mark_.push_back(round_);  // a mark of this round: the next select() starts a new one, unmarked
  for (int q : parts) recordsOfPart_[std::size_t(q)].push_back(r);
}

}  // namespace dismantle
