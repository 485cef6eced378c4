#include "engine/geometry/sweep.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace dismantle {
namespace {

// ---------------------------------------------------------------------------------------------
// Exact signs of sums of triple products. A factor is either a plain vector (a) or a difference
// (a − b) of two input points; a term is ±x·(y × z). The filter evaluates in double and trusts
// the sign when |value| exceeds a bound of the rounding error (orient3d's bound is ~7.8e-16 of
// the permanent; 1e-14 leaves a wide margin); otherwise the sum is recomputed exactly with
// floating-point expansions (nonoverlapping sums of doubles, two-sum and fma two-product).

struct Factor {
  Vec3 a;
  Vec3 b;
  bool diff;
};
Factor D(const Vec3& a, const Vec3& b) { return {a, b, true}; }
Factor V(const Vec3& a) { return {a, Vec3::Zero(), false}; }

struct Term {
  int sign;  // +1 or −1
  Factor x, y, z;
};

using Expansion = std::vector<double>;  // increasing magnitude, nonoverlapping, no zeros

inline void twoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

void grow(Expansion& e, double b) {
  Expansion h;
  h.reserve(e.size() + 1);
  double q = b;
  for (double ei : e) {
    double sum, err;
    twoSum(q, ei, sum, err);
    if (err != 0) h.push_back(err);
    q = sum;
  }
  if (q != 0) h.push_back(q);
  e.swap(h);
}

Expansion add(const Expansion& e, const Expansion& f) {
  Expansion r = e;
  for (double x : f) grow(r, x);
  return r;
}

Expansion mul(const Expansion& e, const Expansion& f) {
  Expansion r;
  for (double x : e)
    for (double y : f) {
      const double p = x * y;
      const double err = std::fma(x, y, -p);
      grow(r, err);
      grow(r, p);
    }
  return r;
}

Expansion negate(Expansion e) {
  for (double& x : e) x = -x;
  return e;
}

int signOf(const Expansion& e) {
  for (auto it = e.rbegin(); it != e.rend(); ++it)
    if (*it != 0) return *it > 0 ? 1 : -1;
  return 0;
}

std::array<Expansion, 3> exact(const Factor& f) {
  std::array<Expansion, 3> r;
  for (int i = 0; i < 3; ++i) {
    if (f.diff) {
      double x, y;
      twoSum(f.a[i], -f.b[i], x, y);
      if (y != 0) r[i].push_back(y);
      if (x != 0) r[i].push_back(x);
    } else if (f.a[i] != 0) {
      r[i].push_back(f.a[i]);
    }
  }
  return r;
}

Expansion exactTripleProduct(const Term& t) {
  const auto x = exact(t.x), y = exact(t.y), z = exact(t.z);
  auto cross = [&](int i, int j) { return add(mul(y[i], z[j]), negate(mul(y[j], z[i]))); };
  Expansion r = add(add(mul(x[0], cross(1, 2)), mul(x[1], cross(2, 0))), mul(x[2], cross(0, 1)));
  return t.sign > 0 ? r : negate(r);
}

Vec3 value(const Factor& f) { return f.diff ? Vec3(f.a - f.b) : f.a; }

template <std::size_t N>
int signOfSum(const std::array<Term, N>& terms) {
  double v = 0, bound = 0;
  for (const Term& t : terms) {
    const Vec3 x = value(t.x), y = value(t.y), z = value(t.z);
    v += t.sign * x.dot(y.cross(z));
    bound += x.cwiseAbs().dot(
        Vec3(std::abs(y[1] * z[2]) + std::abs(y[2] * z[1]), std::abs(y[2] * z[0]) + std::abs(y[0] * z[2]),
             std::abs(y[0] * z[1]) + std::abs(y[1] * z[0])));
  }
  bound *= 1e-14;
  if (v > bound) return 1;
  if (v < -bound) return -1;
  if (bound == 0 && v == 0) {
    // All factors exact zero products or an underflowed bound: decide exactly anyway.
  }
  Expansion sum;
  for (const Term& t : terms) sum = add(sum, exactTripleProduct(t));
  return signOf(sum);
}

int tp(const Factor& x, const Factor& y, const Factor& z) { return signOfSum(std::array<Term, 1>{{{1, x, y, z}}}); }

bool sameSide3(int a, int b, int c) {
  if (a == 0 && b == 0 && c == 0) return false;
  return (a >= 0 && b >= 0 && c >= 0) || (a <= 0 && b <= 0 && c <= 0);
}

// ---------------------------------------------------------------------------------------------
// The feature predicates (closed: touching is a hit; parallel-by-construction is not).

// Vertex p moving by t·w against triangle abc.
bool vertexFace(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& w, SweepExtent ext) {
  const int dn = tp(D(b, a), D(c, a), V(w));
  if (dn == 0) return false;  // motion parallel to the face's plane (or degenerate face)
  const int s0 = tp(D(b, a), D(c, a), D(p, a));
  if (ext == SweepExtent::Ray) {
    if (s0 != 0 && s0 == dn) return false;  // moving away from the plane
  } else {
    if (s0 != 0 && s0 == dn) return false;
    const int s1 = signOfSum(std::array<Term, 2>{{{1, D(b, a), D(c, a), D(p, a)}, {1, D(b, a), D(c, a), V(w)}}});
    if (s0 != 0 && s1 != 0 && s0 == s1) return false;  // does not reach the plane within the segment
  }
  return sameSide3(tp(V(w), D(a, p), D(b, p)), tp(V(w), D(b, p), D(c, p)), tp(V(w), D(c, p), D(a, p)));
}

// Edge pq moving by t·w against the still edge rs.
bool edgeEdge(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s, const Vec3& w, SweepExtent ext) {
  const int sr = tp(D(q, p), V(w), D(r, p));
  const int ss = tp(D(q, p), V(w), D(s, p));
  if (sr == 0 && ss == 0) return false;  // coplanar with the swept parallelogram (or it is degenerate)
  if (sr != 0 && sr == ss) return false;
  const int o1 = tp(D(s, r), D(p, r), D(q, r));
  const int o2 = tp(D(s, r), D(q, r), V(w));
  const int o4 = tp(D(s, r), V(w), D(p, r));
  if (ext == SweepExtent::Ray) return sameSide3(o1, o2, o4);
  if (!sameSide3(o1, o2, o4)) return false;
  const int o3 = signOfSum(std::array<Term, 3>{
      {{-1, D(s, r), D(p, r), D(q, r)}, {1, D(s, r), D(q, r), V(w)}, {1, D(s, r), V(w), D(p, r)}}});
  const int ref = o1 != 0 ? o1 : (o2 != 0 ? o2 : o4);
  return o3 == 0 || o3 == ref;
}

// Approximate contact parameters (only for candidates already known to hit).
double vertexFaceTime(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& w) {
  const Vec3 n = (b - a).cross(c - a);
  const double dn = n.dot(w);
  return dn == 0 ? 0.0 : std::max(0.0, -n.dot(p - a) / dn);
}
double edgeEdgeTime(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s, const Vec3& w) {
  const Vec3 m = s - r;
  const double o1 = m.dot((p - r).cross(q - r));
  const double o2 = m.dot((q - r).cross(w));
  const double o4 = m.dot(w.cross(p - r));
  const double den = o2 + o4;
  return den == 0 ? 0.0 : std::max(0.0, o1 / den);
}

// ---------------------------------------------------------------------------------------------
// Culling: the parameter interval in which two boxes can meet, and a 2D grid in the plane ⊥ w.

struct Interval {
  double lo, hi;
  bool empty() const { return !(lo <= hi); }
};

// t with (m + t·w) ∩ s ≠ ∅, both boxes inflated by `margin`, clipped to the extent.
Interval boxMeetInterval(const Aabb& m, const Aabb& s, const Vec3& w, SweepExtent ext, double margin) {
  Interval r{0.0, ext == SweepExtent::Ray ? std::numeric_limits<double>::infinity() : 1.0};
  for (int i = 0; i < 3; ++i) {
    const double a = s.lo[i] - m.hi[i] - margin, b = s.hi[i] - m.lo[i] + margin;  // need a ≤ t·w ≤ b
    if (w[i] == 0) {
      if (a > 0 || b < 0) return {1, 0};
      continue;
    }
    double t0 = a / w[i], t1 = b / w[i];
    if (t0 > t1) std::swap(t0, t1);
    r.lo = std::max(r.lo, t0);
    r.hi = std::min(r.hi, t1);
    if (r.empty()) return r;
  }
  return r;
}

struct Box2 {
  double x0, y0, x1, y1;
};

class Grid2 {
 public:
  Grid2(const std::vector<Box2>& items, const Box2& region) : n_(items.size()) {
    const int res = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(items.size()))), 1, 128);
    x0_ = region.x0;
    y0_ = region.y0;
    const double ex = std::max(region.x1 - region.x0, 1e-300), ey = std::max(region.y1 - region.y0, 1e-300);
    cell_ = std::max(ex, ey) / res;
    nx_ = std::max(1, static_cast<int>(std::ceil(ex / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(ey / cell_)));
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    for (const Box2& b : items) forCells(b, [&](std::size_t c) { ++start_[c + 1]; });
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(start_.back());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < items.size(); ++i)
      forCells(items[i], [&](std::size_t c) { items_[fill[c]++] = static_cast<int>(i); });
    stamp_.assign(n_, -1);
  }

  // Calls f(item) once for every item whose cells meet the box.
  template <class F>
  void query(const Box2& b, F&& f) {
    ++query_;
    forCells(b, [&](std::size_t c) {
      for (int k = start_[c]; k < start_[c + 1]; ++k)
        if (stamp_[items_[k]] != query_) {
          stamp_[items_[k]] = query_;
          f(items_[k]);
        }
    });
  }

 private:
  template <class F>
  void forCells(const Box2& b, F&& f) const {
    const int i0 = clampX((b.x0 - x0_) / cell_), i1 = clampX((b.x1 - x0_) / cell_);
    const int j0 = clampY((b.y0 - y0_) / cell_), j1 = clampY((b.y1 - y0_) / cell_);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) f(static_cast<std::size_t>(j) * nx_ + i);
  }
  int clampX(double v) const { return std::clamp(static_cast<int>(std::floor(v)), 0, nx_ - 1); }
  int clampY(double v) const { return std::clamp(static_cast<int>(std::floor(v)), 0, ny_ - 1); }

  std::size_t n_;
  double x0_ = 0, y0_ = 0, cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_, items_;
  std::vector<int> stamp_;
  int query_ = 0;
};

// Frame of the plane ⊥ w plus the coordinate along w, and a margin covering rounding.
struct SweepFrame {
  Vec3 e1, e2, dir;
  double len;
  double margin;

  SweepFrame(const Vec3& w, const Aabb& a, const Aabb& b) {
    len = w.norm();
    dir = w / len;
    const Vec3 helper = std::abs(dir.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    e1 = dir.cross(helper).normalized();
    e2 = dir.cross(e1);
    const double scale = std::max({a.lo.cwiseAbs().maxCoeff(), a.hi.cwiseAbs().maxCoeff(),
                                   b.lo.cwiseAbs().maxCoeff(), b.hi.cwiseAbs().maxCoeff(), len, 1e-300});
    margin = 1e-9 * scale;
  }
  Box2 point(const Vec3& p) const {
    const double x = p.dot(e1), y = p.dot(e2);
    return {x - margin, y - margin, x + margin, y + margin};
  }
  template <class It>
  Box2 hull(It first, It last) const {
    Box2 r{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (It it = first; it != last; ++it) {
      const double x = it->dot(e1), y = it->dot(e2);
      r = {std::min(r.x0, x), std::min(r.y0, y), std::max(r.x1, x), std::max(r.y1, y)};
    }
    return {r.x0 - margin, r.y0 - margin, r.x1 + margin, r.y1 + margin};
  }
  // Range of coordinates along dir.
  template <class It>
  Interval along(It first, It last) const {
    Interval r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (It it = first; it != last; ++it) {
      const double z = it->dot(dir);
      r = {std::min(r.lo, z), std::max(r.hi, z)};
    }
    return {r.lo - margin, r.hi + margin};
  }
  // Whether a feature spanning `mov` along dir, moved by t·|w| for t in the extent, can reach `still`.
  bool reaches(const Interval& mov, const Interval& still, SweepExtent ext) const {
    const double lo = (still.lo - mov.hi) / len, hi = (still.hi - mov.lo) / len;
    const double tmax = ext == SweepExtent::Ray ? std::numeric_limits<double>::infinity() : 1.0;
    return hi >= 0 && lo <= tmax;
  }
};

struct Feature {
  Box2 box;
  Interval along;
};

std::array<Vec3, 3> corners(const SweepShape& s, const Tri& t) {
  return {s.vertices()[t[0]], s.vertices()[t[1]], s.vertices()[t[2]]};
}
std::array<Vec3, 2> ends(const SweepShape& s, const std::array<std::uint32_t, 2>& e) {
  return {s.vertices()[e[0]], s.vertices()[e[1]]};
}

// Enumerates every candidate feature pair that survives culling and calls hit(kind, i, j) with
// kind 0 = vertex i of moving vs triangle j of still, 1 = vertex i of still vs triangle j of
// moving, 2 = edge i of moving vs edge j of still. Stops when hit returns true; returns whether it did.
template <class Hit>
bool forCandidates(const SweepShape& mov, const SweepShape& still, const Vec3& w, SweepExtent ext, Hit&& hit) {
  if (mov.triangles().empty() || still.triangles().empty()) return false;
  const SweepFrame fr(w, mov.box(), still.box());
  if (boxMeetInterval(mov.box(), still.box(), w, ext, fr.margin).empty()) return false;

  auto triFeatures = [&](const SweepShape& s) {
    std::vector<Feature> f;
    f.reserve(s.triangles().size());
    for (const Tri& t : s.triangles()) {
      const auto c = corners(s, t);
      f.push_back({fr.hull(c.begin(), c.end()), fr.along(c.begin(), c.end())});
    }
    return f;
  };
  auto edgeFeatures = [&](const SweepShape& s) {
    std::vector<Feature> f;
    f.reserve(s.edges().size());
    for (const auto& e : s.edges()) {
      const auto c = ends(s, e);
      f.push_back({fr.hull(c.begin(), c.end()), fr.along(c.begin(), c.end())});
    }
    return f;
  };
  auto boxesOf = [](const std::vector<Feature>& f) {
    std::vector<Box2> b;
    b.reserve(f.size());
    for (const Feature& x : f) b.push_back(x.box);
    return b;
  };
  auto region = [&](const std::vector<Feature>& f) {
    Box2 r = f.front().box;
    for (const Feature& x : f) r = {std::min(r.x0, x.box.x0), std::min(r.y0, x.box.y0), std::max(r.x1, x.box.x1),
                                    std::max(r.y1, x.box.y1)};
    return r;
  };

  // Vertices of the moving shape against triangles of the still one.
  {
    const auto tris = triFeatures(still);
    Grid2 grid(boxesOf(tris), region(tris));
    for (std::size_t i = 0; i < mov.vertices().size(); ++i) {
      const Vec3& p = mov.vertices()[i];
      const Interval pz{p.dot(fr.dir) - fr.margin, p.dot(fr.dir) + fr.margin};
      bool done = false;
      grid.query(fr.point(p), [&](int j) {
        if (!done && fr.reaches(pz, tris[j].along, ext) && hit(0, i, static_cast<std::size_t>(j))) done = true;
      });
      if (done) return true;
    }
  }
  // Vertices of the still shape against triangles of the moving one (relative motion −w).
  {
    const auto tris = triFeatures(mov);
    Grid2 grid(boxesOf(tris), region(tris));
    for (std::size_t i = 0; i < still.vertices().size(); ++i) {
      const Vec3& r = still.vertices()[i];
      const Interval rz{r.dot(fr.dir) - fr.margin, r.dot(fr.dir) + fr.margin};
      bool done = false;
      grid.query(fr.point(r), [&](int j) {
        if (!done && fr.reaches(tris[j].along, rz, ext) && hit(1, i, static_cast<std::size_t>(j))) done = true;
      });
      if (done) return true;
    }
  }
  // Edges against edges.
  if (!mov.edges().empty() && !still.edges().empty()) {
    const auto se = edgeFeatures(still);
    const auto me = edgeFeatures(mov);
    Grid2 grid(boxesOf(se), region(se));
    for (std::size_t i = 0; i < me.size(); ++i) {
      bool done = false;
      grid.query(me[i].box, [&](int j) {
        if (!done && fr.reaches(me[i].along, se[j].along, ext) && hit(2, i, static_cast<std::size_t>(j))) done = true;
      });
      if (done) return true;
    }
  }
  return false;
}

bool exactPair(const SweepShape& mov, const SweepShape& still, const Vec3& w, SweepExtent ext, int kind,
               std::size_t i, std::size_t j) {
  if (kind == 0) {
    const auto c = corners(still, still.triangles()[j]);
    return vertexFace(mov.vertices()[i], c[0], c[1], c[2], w, ext);
  }
  if (kind == 1) {
    const auto c = corners(mov, mov.triangles()[j]);
    return vertexFace(still.vertices()[i], c[0], c[1], c[2], Vec3(-w), ext);
  }
  const auto a = ends(mov, mov.edges()[i]);
  const auto b = ends(still, still.edges()[j]);
  return edgeEdge(a[0], a[1], b[0], b[1], w, ext);
}

}  // namespace

SweepShape::SweepShape(const Mesh& mesh, const Vec3& offset) : triangles_(mesh.triangles) {
  vertices_.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) {
    vertices_.push_back(v + offset);
    box_.extend(vertices_.back());
  }
  for (const Tri& t : triangles_)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      edges_.push_back({a, b});
    }
  std::sort(edges_.begin(), edges_.end());
  edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
}

SweepShape SweepShape::translated(const Vec3& t) const {
  SweepShape s = *this;
  s.box_ = Aabb{};
  for (Vec3& v : s.vertices_) {
    v += t;
    s.box_.extend(v);
  }
  return s;
}

bool sweepHits(const SweepShape& moving, const SweepShape& still, const Vec3& w, SweepExtent extent) {
  return forCandidates(moving, still, w, extent, [&](int kind, std::size_t i, std::size_t j) {
    return exactPair(moving, still, w, extent, kind, i, j);
  });
}

bool sweepHitsBruteForce(const SweepShape& moving, const SweepShape& still, const Vec3& w, SweepExtent extent) {
  for (std::size_t i = 0; i < moving.vertices().size(); ++i)
    for (std::size_t j = 0; j < still.triangles().size(); ++j)
      if (exactPair(moving, still, w, extent, 0, i, j)) return true;
  for (std::size_t i = 0; i < still.vertices().size(); ++i)
    for (std::size_t j = 0; j < moving.triangles().size(); ++j)
      if (exactPair(moving, still, w, extent, 1, i, j)) return true;
  for (std::size_t i = 0; i < moving.edges().size(); ++i)
    for (std::size_t j = 0; j < still.edges().size(); ++j)
      if (exactPair(moving, still, w, extent, 2, i, j)) return true;
  return false;
}

bool pathHits(const SweepShape& moving, const SweepShape& still, const std::vector<Vec3>& legs) {
  SweepShape at = moving;
  for (std::size_t k = 0; k < legs.size(); ++k) {
    const bool last = k + 1 == legs.size();
    if (legs[k].squaredNorm() == 0) continue;
    if (sweepHits(at, still, legs[k], last ? SweepExtent::Ray : SweepExtent::Segment)) return true;
    if (!last) at = at.translated(legs[k]);
  }
  return false;
}

std::optional<double> firstContact(const SweepShape& moving, const SweepShape& still, const Vec3& w,
                                   SweepExtent extent) {
  std::optional<double> best;
  forCandidates(moving, still, w, extent, [&](int kind, std::size_t i, std::size_t j) {
    if (!exactPair(moving, still, w, extent, kind, i, j)) return false;
    double t;
    if (kind == 0) {
      const auto c = corners(still, still.triangles()[j]);
      t = vertexFaceTime(moving.vertices()[i], c[0], c[1], c[2], w);
    } else if (kind == 1) {
      const auto c = corners(moving, moving.triangles()[j]);
      t = vertexFaceTime(still.vertices()[i], c[0], c[1], c[2], Vec3(-w));
    } else {
      const auto a = ends(moving, moving.edges()[i]);
      const auto b = ends(still, still.edges()[j]);
      t = edgeEdgeTime(a[0], a[1], b[0], b[1], w);
    }
    if (!best || t < *best) best = t;
    return false;  // keep looking for an earlier contact
  });
  return best;
}

}  // namespace dismantle
