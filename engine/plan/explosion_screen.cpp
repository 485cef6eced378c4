#include "engine/plan/explosion_screen.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

namespace dismantle {

Vec3 ExplosionView::forward() const { return up.cross(right); }

Aabb screenRect(const Aabb& box, const ExplosionView& view) {
  if (box.empty()) return box;
  const Vec3 c = box.center(), h = 0.5 * (box.hi - box.lo), f = view.forward();
  // The projected corners' extent: the half-size along an axis a is sum_k |a_k| h_k.
  const Vec3 half(view.right.cwiseAbs().dot(h), view.up.cwiseAbs().dot(h), f.cwiseAbs().dot(h));
  const Vec3 mid(view.right.dot(c), view.up.dot(c), f.dot(c));
  return Aabb{mid - half, mid + half};
}

Vec3 screenMotion(const Vec3& u, const ExplosionView& view) {
  return Vec3(view.right.dot(u), view.up.dot(u), view.forward().dot(u));
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The open interval of t left by constraints c + d·t < 0.
struct LinearSet {
  double lo, hi;
  void below(double c, double d) {
    if (d > 0) {
      hi = std::min(hi, -c / d);
    } else if (d < 0) {
      lo = std::max(lo, -c / d);
    } else if (c >= 0) {
      hi = lo;  // never
    }
  }
};

}  // namespace

void screenOverlapIntervals(const Aabb& a, const Vec3& w, const Aabb& o, double gap, const ExplosionView& v,
                            std::vector<TravelInterval>& out) {
  if (a.empty() || o.empty()) return;
  // The largest depth difference between their points at travel t is max(k1 + wz·t, k2 − wz·t).
  const double k1 = a.hi.z() - o.lo.z(), k2 = o.hi.z() - a.lo.z();
  // On a piece of t in (lo, hi) where it is k + m·t, the margin along x is gap + sx·(k + m·t) and
  // overlapping along x means  a.xlo + t·wx < o.xhi + margin  and  o.xlo − margin < a.xhi + t·wx.
  auto piece = [&](double k, double m, double lo, double hi) {
    LinearSet s{lo, hi};
    const double gx = gap + v.spreadX * k, gy = gap + v.spreadY * k, mx = v.spreadX * m, my = v.spreadY * m;
    s.below(a.lo.x() - o.hi.x() - gx, w.x() - mx);
    s.below(o.lo.x() - a.hi.x() - gx, -w.x() - mx);
    s.below(a.lo.y() - o.hi.y() - gy, w.y() - my);
    s.below(o.lo.y() - a.hi.y() - gy, -w.y() - my);
    return s;
  };
  if (w.z() == 0 || (v.spreadX == 0 && v.spreadY == 0)) {
    const LinearSet s = piece(std::max(k1, k2), 0, -kInf, kInf);
    if (s.lo < s.hi) out.emplace_back(s.lo, s.hi);
    return;
  }
  // The break: where the two are equal (their depth centres level). Before it the one falling
  // with t is the larger.
  const double tb = (k2 - k1) / (2 * w.z());
  const LinearSet before = w.z() > 0 ? piece(k2, -w.z(), -kInf, tb) : piece(k1, w.z(), -kInf, tb);
  const LinearSet after = w.z() > 0 ? piece(k1, w.z(), tb, kInf) : piece(k2, -w.z(), tb, kInf);
  const bool b = before.lo < before.hi, c = after.lo < after.hi;
  if (b && c && before.hi == tb && after.lo == tb) {
    out.emplace_back(before.lo, after.hi);  // blocked through the break
    return;
  }
  if (b) out.emplace_back(before.lo, before.hi);
  if (c) out.emplace_back(after.lo, after.hi);
}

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
  // What the rectangle sweeps over travel 0..limit: records outside it, with the largest margin
  // they could need over that travel (the depth difference is convex in t: largest at an end),
  // cannot matter (a cheap rejection: the loop is over every record, so the layout is quadratic
  // in the partitions).
  Aabb swept = rect;
  swept.extend(rect.translated(limit * w));
  std::vector<TravelInterval> found;
  auto block = [&](const Aabb& o) {
    if (o.empty()) return;
    const double k1 = rect.hi.z() - o.lo.z(), k2 = o.hi.z() - rect.lo.z();
    const double depth = std::max({k1, k2, k1 + limit * w.z(), k2 - limit * w.z()});
    const double gx = gap + view_.spreadX * depth, gy = gap + view_.spreadY * depth;
    if (!(swept.lo.x() < o.hi.x() + gx && o.lo.x() - gx < swept.hi.x() && swept.lo.y() < o.hi.y() + gy &&
          o.lo.y() - gy < swept.hi.y()))
      return;
    found.clear();
    screenOverlapIntervals(rect, w, o, gap, view_, found);
    for (const TravelInterval& iv : found)
      if (iv.second > 0 && iv.second <= limit) out.push_back(iv);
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
