#include "engine/geometry/penetration.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <set>

#include "engine/geometry/mesh_topology.h"
#include "engine/geometry/triangle_distance.h"

namespace dismantle {
namespace {

std::vector<std::pair<std::uint32_t, std::uint32_t>> uniqueEdges(const Mesh& m) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const Tri& t : m.triangles)
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  return {edges.begin(), edges.end()};
}

// Vertices, then edge points at most `spacing` apart (shared by the fast walk and the oracle).
std::vector<Vec3> featurePointsOf(const Mesh& m, double spacing) {
  std::vector<Vec3> points = m.vertices;
  if (!(spacing > 0)) return points;
  for (const auto& [a, b] : uniqueEdges(m)) {
    const Vec3 &p = m.vertices[a], &q = m.vertices[b];
    const double n = std::ceil((q - p).norm() / spacing);
    for (double i = 1; i < n; ++i) points.push_back(p + (i / n) * (q - p));
  }
  return points;
}

// A finite polyline of translations, walked by arc length.
struct Polyline {
  std::vector<Vec3> corner{Vec3::Zero()};  // cumulative translation at each corner
  std::vector<double> at{0.0};             // arc length at each corner
  explicit Polyline(const std::vector<Vec3>& legs) {
    for (const Vec3& w : legs) {
      corner.push_back(corner.back() + w);
      at.push_back(at.back() + w.norm());
    }
  }
  double length() const { return at.back(); }
  std::size_t legs() const { return corner.size() - 1; }
  Vec3 position(double s) const {
    std::size_t k = 0;
    while (k + 1 < legs() && at[k + 1] < s) ++k;
    const double len = at[k + 1] - at[k];
    const double f = len > 0 ? std::clamp((s - at[k]) / len, 0.0, 1.0) : 0.0;
    return corner[k] + f * (corner[k + 1] - corner[k]);
  }
};

// Arc-length interval [s0, s1] of leg k during which p0 + position(s) is in box (empty: s0 > s1).
std::pair<double, double> legInBox(const Polyline& path, std::size_t k, const Vec3& p0, const Aabb& box) {
  const Vec3 a = p0 + path.corner[k], w = path.corner[k + 1] - path.corner[k];
  double t0 = 0, t1 = 1;
  for (int ax = 0; ax < 3; ++ax) {
    if (w[ax] == 0) {
      if (a[ax] < box.lo[ax] || a[ax] > box.hi[ax]) return {1, 0};
      continue;
    }
    double u = (box.lo[ax] - a[ax]) / w[ax], v = (box.hi[ax] - a[ax]) / w[ax];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
  }
  if (t0 > t1) return {1, 0};
  const double len = path.at[k + 1] - path.at[k];
  return {path.at[k] + t0 * len, path.at[k] + t1 * len};
}

// Largest signed distance in `solid` (its frame) of the point p0 + sign·position(s) over the path;
// floor only speeds the skips up; depths up to `rounding` count as 0.
double walkPoint(const DepthSolid& solid, const Polyline& path, const Vec3& p0, double sign, double step, double floor,
                 const Aabb& box, double rounding, double stopAbove) {
  double best = 0;
  std::vector<double> ts;
  for (std::size_t k = 0; k < path.legs(); ++k) {
    const Vec3 start = p0 + sign * path.corner[k];
    const Vec3 w = sign * (path.corner[k + 1] - path.corner[k]);
    const double len = w.norm();
    if (!(len > 0)) continue;
    // The box test is on the point itself; signed distance outside the box is <= 0 anyway.
    const Polyline one({w});
    const auto [s0, s1] = legInBox(one, 0, start, box);
    if (s0 > s1) continue;
    ts.assign({s0 / len, s1 / len});
    solid.segmentEvents(start + s0 / len * w, start + s1 / len * w, ts);
    for (std::size_t e = 2; e < ts.size(); ++e) ts[e] = s0 / len + ts[e] * (s1 - s0) / len;
    std::sort(ts.begin(), ts.end());
    for (std::size_t e = 0; e + 1 < ts.size(); ++e) {
      const double u0 = ts[e] * len, u1 = ts[e + 1] * len;
      if (!(u1 > u0) && e > 0) continue;
      const auto at = [&](double s) { return solid.signedDistance(start + (s / len) * w); };
      // Constant side between events: outside or on the surface at both ends and the middle
      // means the whole piece is (up to rounding); inside, distances need no more inside tests.
      const double v0 = at(u0), v1 = at(u1), vm = at(0.5 * (u0 + u1));
      if (std::max({v0, v1, vm}) <= rounding) continue;
      best = std::max({best, v0, v1, vm});
      const bool inside = vm > rounding && v0 >= -rounding && v1 >= -rounding;  // else a crossing was missed
      for (double s = u0; s <= u1 && best <= stopAbove;) {
        const double v = inside ? solid.distance(start + (s / len) * w) : at(s);
        best = std::max(best, v);
        const double b = std::max(best, floor), h = std::max(step, b / 16);
        s += std::max(b + h - v, h);
      }
      if (best > stopAbove) return best;
    }
  }
  return best > rounding ? best : 0.0;
}

double walkAll(const DepthSolid& solid, const Vec3& solidOffset, const std::vector<Vec3>& points, const Vec3& pointsOffset,
               const Polyline& path, double sign, double step, double floor, double stopAbove) {
  // Point in the solid's frame: point + pointsOffset − solidOffset (+ sign · motion).
  const Vec3 shift = pointsOffset - solidOffset;
  const Aabb box{solid.box().lo - Vec3::Constant(step), solid.box().hi + Vec3::Constant(step)};
  const double rounding = 1e-9 * (1.0 + box.diagonal() + box.hi.cwiseAbs().maxCoeff() + shift.norm() + path.length());
  std::atomic<bool> found{false};  // some point is deeper than stopAbove: the rest may stop
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, points.size(), 64), 0.0,
      [&](const tbb::blocked_range<std::size_t>& r, double m) {
        for (std::size_t i = r.begin(); i < r.end() && !(m > stopAbove) && !found.load(std::memory_order_relaxed); ++i)
          m = std::max(m, walkPoint(solid, path, points[i] + shift, sign, step, floor, box, rounding, stopAbove));
        if (m > stopAbove) found.store(true, std::memory_order_relaxed);
        return m;
      },
      [](double a, double b) { return std::max(a, b); });
}

double bruteSignedDistance(const Mesh& m, bool closed, const Vec3& p) {
  double d2 = std::numeric_limits<double>::infinity();
  for (const Tri& t : m.triangles)
    d2 = std::min(d2, pointTriangleDistanceSq(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
  const double d = std::sqrt(d2);
  return closed && std::abs(windingNumber(m, p)) > 0.5 ? d : -d;
}

}  // namespace

DepthSolid::DepthSolid(Mesh mesh, double spacing) : mesh_(std::make_unique<Mesh>(std::move(mesh))) {
  const MeshTopology topo = buildTopology(*mesh_);
  closed_ = topo.closedManifold() && signedVolume6(*mesh_) != 0 && !mesh_->triangles.empty();
  inside_ = std::make_unique<SolidInsideTest>(*mesh_);
  bvh_ = Bvh::ofTriangles(*mesh_);
  box_ = mesh_->bbox();
  points_ = featurePointsOf(*mesh_, spacing);
}

double DepthSolid::distance(const Vec3& p) const {
  double bound = std::numeric_limits<double>::infinity();
  const Mesh& m = *mesh_;
  bvh_.nearestFirst(
      [&](const Aabb& b) {
        const Vec3 d = (b.lo - p).cwiseMax(p - b.hi).cwiseMax(Vec3::Zero());
        return d.squaredNorm();
      },
      [&](std::uint32_t t) {
        const Tri& tri = m.triangles[t];
        bound = std::min(bound, pointTriangleDistanceSq(p, m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]]));
      },
      bound);
  return std::sqrt(bound);
}

double DepthSolid::signedDistance(const Vec3& p) const {
  const double d = distance(p);
  // On the surface (resting contacts) the inside test is ambiguous and slow, and the depth 0 anyway.
  const double rounding = 1e-9 * (box_.diagonal() + box_.hi.cwiseAbs().maxCoeff() + p.cwiseAbs().maxCoeff());
  return closed_ && d > rounding && inside_->inside(p) ? d : -d;
}

void DepthSolid::segmentEvents(const Vec3& a, const Vec3& b, std::vector<double>& ts) const {
  const Vec3 d = b - a;
  const double scale = box_.diagonal() + (a - box_.center()).norm() + d.norm();
  const double pad = 1e-9 * scale;
  const Mesh& m = *mesh_;
  bvh_.traverse(
      [&](const Aabb& box) {
        // Slab test of the segment against the box grown by pad.
        double t0 = 0, t1 = 1;
        for (int k = 0; k < 3; ++k) {
          const double lo = box.lo[k] - pad - a[k], hi = box.hi[k] + pad - a[k];
          if (d[k] == 0) {
            if (lo > 0 || hi < 0) return false;
            continue;
          }
          double u = lo / d[k], v = hi / d[k];
          if (u > v) std::swap(u, v);
          t0 = std::max(t0, u);
          t1 = std::min(t1, v);
        }
        return t0 <= t1;
      },
      [&](std::uint32_t tri) {
        // Möller–Trumbore with slack on the barycentric bounds; parallel triangles are skipped
        // (a point sliding in a face's plane stays on the surface there).
        const Tri& t = m.triangles[tri];
        const Vec3& p0 = m.vertices[t[0]];
        const Vec3 e1 = m.vertices[t[1]] - p0, e2 = m.vertices[t[2]] - p0;
        const Vec3 pv = d.cross(e2);
        const double det = e1.dot(pv);
        if (std::abs(det) <= 1e-12 * e1.norm() * e2.norm() * d.norm()) return true;
        const double inv = 1.0 / det;
        const Vec3 tv = a - p0;
        const double u = tv.dot(pv) * inv;
        const Vec3 qv = tv.cross(e1);
        const double v = d.dot(qv) * inv;
        const double slack = 1e-7;
        if (u < -slack || v < -slack || u + v > 1 + slack) return true;
        const double s = e2.dot(qv) * inv;
        if (s >= -slack && s <= 1 + slack) ts.push_back(std::clamp(s, 0.0, 1.0));
        return true;
      });
}

std::vector<Vec3> clipPathToBox(const Aabb& movingBox, const std::vector<Vec3>& legs, const Aabb& still) {
  std::vector<Vec3> out(legs.begin(), legs.end());
  if (out.empty()) return out;
  Vec3 before = Vec3::Zero();
  for (std::size_t k = 0; k + 1 < out.size(); ++k) before += out[k];
  const Aabb at = movingBox.translated(before);
  const Vec3 w = out.back();
  // Last t >= 0 at which at + t·w still meets `still` (slab test per axis).
  double lo = 0, hi = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double l = still.lo[a] - at.hi[a], h = still.hi[a] - at.lo[a];
    if (w[a] == 0) {
      if (l > 0 || h < 0) hi = -1;
      continue;
    }
    double t0 = l / w[a], t1 = h / w[a];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  out.back() = lo <= hi && std::isfinite(hi) ? Vec3(hi * w) : Vec3::Zero();
  return out;
}

double maxPenetration(const PenetrationQuery& q, double floor) {
  const Aabb movingBox = q.moving->box().translated(q.movingOffset);
  const Aabb stillBox = q.still->box().translated(q.stillOffset);
  const Polyline path(q.toInfinity ? clipPathToBox(movingBox, q.legs, stillBox) : q.legs);
  // The moving part's points in the still solid, and the still part's points in the moving solid
  // (which, relative to it, move backwards).
  double best = floor;
  if (q.still->closed())
    best = std::max(best, walkAll(*q.still, q.stillOffset, q.moving->featurePoints(), q.movingOffset, path, 1.0, q.step, best,
                                  q.stopAbove));
  if (q.moving->closed() && !(best > q.stopAbove))
    best = std::max(best, walkAll(*q.moving, q.movingOffset, q.still->featurePoints(), q.stillOffset, path, -1.0, q.step, best,
                                  q.stopAbove));
  return best;
}

double maxPenetrationBruteForce(const PenetrationQuery& q) {
  const Aabb movingBox = q.moving->box().translated(q.movingOffset);
  const Aabb stillBox = q.still->box().translated(q.stillOffset);
  const Polyline path(q.toInfinity ? clipPathToBox(movingBox, q.legs, stillBox) : q.legs);
  std::vector<double> times;
  for (std::size_t k = 0; k < path.legs(); ++k)
    for (double s = path.at[k]; s < path.at[k + 1]; s += q.step) times.push_back(s);
  times.push_back(path.length());
  double best = 0;
  const bool stillClosed = q.still->closed(), movingClosed = q.moving->closed();
  for (double s : times) {
    const Vec3 t = path.position(s);
    if (stillClosed)
      for (const Vec3& p : q.moving->featurePoints())
        best = std::max(best, bruteSignedDistance(q.still->mesh(), true, p + q.movingOffset + t - q.stillOffset));
    if (movingClosed)
      for (const Vec3& p : q.still->featurePoints())
        best = std::max(best, bruteSignedDistance(q.moving->mesh(), true, p + q.stillOffset - t - q.movingOffset));
  }
  return best;
}

}  // namespace dismantle
