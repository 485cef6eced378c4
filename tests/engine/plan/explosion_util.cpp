#include "explosion_util.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace dismantle::test {

Aabb shownBox(const Planner& p, int x, const ExplosionLayout& lay) {
  Aabb b;
  for (int q : p.tree().node(x).parts) b.extend(p.index().partBox(q).translated(lay.partOffset[std::size_t(q)]));
  return b;
}

bool nestedIn(const Planner& p, int x, int y) {
  for (int a = x; a >= 0; a = p.tree().node(a).parent)
    if (a == y) return true;
  return false;
}

bool apartRects(const Rect& a, const Rect& b) { return a[2] <= b[0] || b[2] <= a[0] || a[3] <= b[1] || b[3] <= a[1]; }

std::optional<Rect> Perspective::visibleRect(const Aabb& b) const {
  if (b.empty()) return std::nullopt;
  // The eye inside the box: it fills the picture.
  if ((eye.array() >= b.lo.array()).all() && (eye.array() <= b.hi.array()).all()) return Rect{-tanX, -tanY, tanX, tanY};
  const Vec3 f = view.forward();
  auto inCamera = [&](const Vec3& p) {
    const Vec3 o = p - eye;
    return Vec3(o.dot(view.right), o.dot(view.up), o.dot(f));
  };
  // The frustum's planes n·q + c >= 0 in camera space: a near plane just in front of the eye,
  // then the four sides.
  const double nearDepth = 1e-9 * (1 + (b.hi - b.lo).norm() + (b.center() - eye).norm());
  const Eigen::Vector4d planes[5] = {
      {0, 0, 1, -nearDepth}, {-1, 0, tanX, 0}, {1, 0, tanX, 0}, {0, -1, tanY, 0}, {0, 1, tanY, 0}};
  // The visible part of the box is the box clipped to the frustum; the extremes of its picture
  // lie on its faces clipped so (a vertex made of frustum planes alone is the eye's, handled above).
  const double inf = std::numeric_limits<double>::infinity();
  Rect r{inf, inf, -inf, -inf};
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      std::vector<Vec3> poly, clipped;
      for (int k : {0, 1, 3, 2}) {  // the face's corners in order round it
        Vec3 p;
        p[axis] = side ? b.hi[axis] : b.lo[axis];
        p[a1] = k & 1 ? b.hi[a1] : b.lo[a1];
        p[a2] = k & 2 ? b.hi[a2] : b.lo[a2];
        poly.push_back(inCamera(p));
      }
      for (const Eigen::Vector4d& pl : planes) {  // Sutherland–Hodgman
        clipped.clear();
        for (std::size_t i = 0; i < poly.size(); ++i) {
          const Vec3 &p = poly[i], &q = poly[(i + 1) % poly.size()];
          const double dp = pl.head<3>().dot(p) + pl[3], dq = pl.head<3>().dot(q) + pl[3];
          if (dp >= 0) clipped.push_back(p);
          if ((dp >= 0) != (dq >= 0)) clipped.push_back(p + (dp / (dp - dq)) * (q - p));
        }
        poly.swap(clipped);
      }
      for (const Vec3& q : poly) {
        const double x = std::clamp(q.x() / q.z(), -tanX, tanX), y = std::clamp(q.y() / q.z(), -tanY, tanY);
        r[0] = std::min(r[0], x), r[2] = std::max(r[2], x), r[1] = std::min(r[1], y), r[3] = std::max(r[3], y);
      }
    }
  if (!(r[2] >= r[0])) return std::nullopt;
  return r;
}

Perspective framing(const std::vector<Vec3>& points, const ExplosionView& v, double tanX, double tanY,
                    const Vec3& target, double farther) {
  const Vec3 f = v.forward();
  double d = 0;
  for (const Vec3& p : points) {
    const Vec3 o = p - target;
    d = std::max({d, std::abs(o.dot(v.right)) / tanX - o.dot(f), std::abs(o.dot(v.up)) / tanY - o.dot(f),
                  1e-6 - o.dot(f)});
  }
  return {target - farther * d * f, v, tanX, tanY};
}

std::vector<Vec3> drawnCorners(const Planner& p, const ExplosionLayout& lay, Aabb& all) {
  std::vector<Vec3> corners;
  all = Aabb{};
  for (int q = 0; q < int(lay.partOffset.size()); ++q) {
    const Aabb b = p.index().partBox(q).translated(lay.partOffset[std::size_t(q)]);
    all.extend(b);
    for (int k = 0; k < 8; ++k)
      corners.emplace_back(k & 1 ? b.hi.x() : b.lo.x(), k & 2 ? b.hi.y() : b.lo.y(), k & 4 ? b.hi.z() : b.lo.z());
  }
  return corners;
}

int perspectiveOverlaps(const Planner& p, const PlanResult& r, const ExplosionLayout& lay, const Perspective& cam,
                        int& pairs, const std::vector<int>& skip) {
  auto covers = [&](const Aabb& a, const Aabb& b) {
    const std::optional<Rect> ra = cam.visibleRect(a), rb = cam.visibleRect(b);
    return ra && rb && !apartRects(*ra, *rb);
  };
  auto skipped = [&](int x) { return std::find(skip.begin(), skip.end(), x) != skip.end(); };
  int overlaps = 0;
  for (std::size_t i = 0; i < r.sequence.size(); ++i) {
    const int x = r.sequence[i].partition;
    if (skipped(x)) continue;
    const Aabb shown = shownBox(p, x, lay);
    overlaps += covers(shown, shown.translated(-lay.partitionOffset.at(x)));
    for (std::size_t j = i + 1; j < r.sequence.size(); ++j) {
      const int y = r.sequence[j].partition;
      if (skipped(y) || nestedIn(p, x, y) || nestedIn(p, y, x)) continue;
      ++pairs;
      overlaps += covers(shown, shownBox(p, y, lay));
    }
  }
  return overlaps;
}

}  // namespace dismantle::test
