#include "engine/preprocess/cspace/query_region.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/parallel_invoke.h>

#include "engine/preprocess/cspace/sample_directions_impl.h"

namespace dismantle::cspace {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// lo <= n·x <= hi (either bound may be infinite); |n| per component and the padding's slack
// once the padding is known (Family::pad), since the rasterisation tests every slab many times.
struct Slab {
  double n[3];
  double lo, hi;
  double an[3] = {0, 0, 0};
  double slack = 0;
};

// A convex cover of one family of queries: the intersection of its slabs.
struct Family {
  Slab s[5];
  int count = 0;
  void add(const double* n, double lo, double hi) {
    Slab& x = s[count++];
    for (int c = 0; c < 3; ++c) x.n[c] = n[c];
    x.lo = lo;
    x.hi = hi;
  }
  // Loosens every slab by pad along each axis (the slack below).
  void pad(double p) {
    for (int k = 0; k < count; ++k) {
      Slab& x = s[k];
      for (int c = 0; c < 3; ++c) x.an[c] = std::abs(x.n[c]);
      x.slack = p * (x.an[0] + x.an[1] + x.an[2]);
    }
  }
  // The closed box (centre c, half extents e) may meet the padded cover.
  bool meets(const double* c, const double* e) const {
    for (int k = 0; k < count; ++k) {
      const Slab& x = s[k];
      const double proj = dot(x.n, c);
      const double r = dot(x.an, e);
      if (proj + r < x.lo - x.slack || proj - r > x.hi + x.slack) return false;
    }
    return true;
  }
};

// The open ray {q + t·d : t > 0} (its closure): ahead of q along d, on q's line across it.
Family rayFamily(const double* q, const double* d) {
  double u[3], w[3];
  frustumBasis(d, u, w);
  Family f;
  f.add(d, dot(d, q), kInf);
  f.add(u, dot(u, q), dot(u, q));
  f.add(w, dot(w, q), dot(w, q));
  return f;
}

// Rays from q along directions[first, last) that lie within a narrow cone around their mean a:
// the pyramid a·(x − q) >= 0, |u·(x − q)| <= hu·a·(x − q), |w·(x − q)| <= hw·a·(x − q).
bool coneFamily(const double* q, const std::vector<AnyHitQuery>& rays, std::size_t first, std::size_t last,
                Family& f) {
  double a[3] = {0, 0, 0};
  for (std::size_t i = first; i < last; ++i)
    for (int c = 0; c < 3; ++c) a[c] += rays[i].d[c];
  const double len = std::sqrt(dot(a, a));
  if (!(len > 0)) return false;
  for (double& x : a) x /= len;
  double u[3], w[3];
  frustumBasis(a, u, w);
  double hu = 0, hw = 0;
  for (std::size_t i = first; i < last; ++i) {
    const double* d = rays[i].d;
    const double along = dot(a, d);
    if (!(along > 0.5 * std::sqrt(dot(d, d)))) return false;
    hu = std::max(hu, std::abs(dot(u, d)) / along);
    hw = std::max(hw, std::abs(dot(w, d)) / along);
  }
  // Slack for the rounding of the ratios (relative) and of a sample on the axis (absolute).
  hu = hu * (1 + 1e-9) + 1e-12;
  hw = hw * (1 + 1e-9) + 1e-12;
  f.count = 0;
  f.add(a, dot(a, q), kInf);
  for (const auto& [axis, h] : {std::pair<const double*, double>{u, hu}, std::pair<const double*, double>{w, hw}})
    for (const double sign : {1.0, -1.0}) {
      const double n[3] = {sign * axis[0] - h * a[0], sign * axis[1] - h * a[1], sign * axis[2] - h * a[2]};
      f.add(n, -kInf, dot(n, q));
    }
  return true;
}

// Secondary rays {o + T·p + t·s : t > 0} for T in [t0, t1]: a strip of the plane through o
// spanned by p and s. m = p − (p·s)s is p's part across s, so m·x grows with T alone.
bool stripFamily(const double* o, const double* p, const double* s, double t0, double t1, Family& f) {
  double n[3] = {p[1] * s[2] - p[2] * s[1], p[2] * s[0] - p[0] * s[2], p[0] * s[1] - p[1] * s[0]};
  const double len = std::sqrt(dot(n, n));
  if (!(len > 0.5)) return false;  // p and s of a dual are perpendicular unit vectors
  for (double& x : n) x /= len;
  const double ps = dot(p, s);
  const double m[3] = {p[0] - ps * s[0], p[1] - ps * s[1], p[2] - ps * s[2]};
  const double mp = dot(m, p);
  if (!(mp > 0)) return false;
  f.count = 0;
  f.add(n, dot(n, o), dot(n, o));
  f.add(m, dot(m, o) + t0 * mp, dot(m, o) + t1 * mp);
  f.add(s, dot(s, o) + std::min(t0 * ps, t1 * ps), kInf);
  return true;
}

// The primary segment {o + t·p : 0 <= t <= L}.
Family segmentFamily(const double* o, const double* p, double L) {
  double u[3], w[3];
  frustumBasis(p, u, w);
  Family f;
  f.add(p, dot(p, o), dot(p, o) + L * dot(p, p));
  f.add(u, dot(u, o), dot(u, o));
  f.add(w, dot(w, o), dot(w, o));
  return f;
}

bool sameBase(const RayOrigin& x, const RayOrigin& y) {
  return x.o[0] == y.o[0] && x.o[1] == y.o[1] && x.o[2] == y.o[2] && x.p[0] == y.p[0] && x.p[1] == y.p[1] &&
         x.p[2] == y.p[2];
}
bool sameDir(const double* x, const double* y) { return x[0] == y[0] && x[1] == y[1] && x[2] == y[2]; }

// The families of a job's queries, in plan() order: runs of rays from one point whose directions
// stay within 45° of the run's first (a singular action's samples), runs along one direction
// whose start slides along one primary (a dual's secondary stops), single rays, segments.
std::vector<Family> familiesOf(const std::vector<AnyHitQuery>& rays, const std::vector<FirstStopQuery>& segs,
                               double delta) {
  std::vector<Family> out;
  const std::size_t n = rays.size();
  std::size_t i = 0;
  while (i < n) {
    const AnyHitQuery& r = rays[i];
    double q[3];
    for (int c = 0; c < 3; ++c) q[c] = r.r.o[c] + r.r.T * r.r.p[c];
    std::size_t j = i + 1;
    while (j < n && sameBase(r.r, rays[j].r) && rays[j].r.T == r.r.T &&
           dot(rays[j].d, r.d) >= 0.7 * std::sqrt(dot(r.d, r.d) * dot(rays[j].d, rays[j].d)))
      ++j;
    Family f;
    if (j - i >= 2 && coneFamily(q, rays, i, j, f)) {
      out.push_back(f);
      i = j;
      continue;
    }
    j = i + 1;
    double t0 = r.r.T, t1 = r.r.T;
    while (j < n && sameBase(r.r, rays[j].r) && sameDir(rays[j].d, r.d)) {
      t0 = std::min(t0, rays[j].r.T);
      t1 = std::max(t1, rays[j].r.T);
      ++j;
    }
    if (j - i >= 2 && stripFamily(r.r.o, r.r.p, r.d, t0, t1, f)) {
      out.push_back(f);
      i = j;
      continue;
    }
    out.push_back(rayFamily(q, r.d));  // one ray (or a run the covers above refuse)
    ++i;
  }
  for (const FirstStopQuery& s : segs) out.push_back(segmentFamily(s.o, s.p, stopDistance(s.lastStop, delta)));
  return out;
}

// Sorts the families by their slabs and keeps one of each (exact equality of every number).
void dropDuplicates(std::vector<Family>& fams) {
  auto key = [](const Family& f) {
    std::vector<double> k;
    k.reserve(1 + 5 * static_cast<std::size_t>(f.count));
    k.push_back(f.count);
    for (int i = 0; i < f.count; ++i) k.insert(k.end(), {f.s[i].n[0], f.s[i].n[1], f.s[i].n[2], f.s[i].lo, f.s[i].hi});
    return k;
  };
  std::vector<std::pair<std::vector<double>, std::size_t>> keyed;
  keyed.reserve(fams.size());
  for (std::size_t i = 0; i < fams.size(); ++i) keyed.emplace_back(key(fams[i]), i);
  std::sort(keyed.begin(), keyed.end());
  std::vector<Family> unique;
  unique.reserve(fams.size());
  for (std::size_t i = 0; i < keyed.size(); ++i)
    if (i == 0 || keyed[i].first != keyed[i - 1].first) unique.push_back(fams[keyed[i].second]);
  fams.swap(unique);
}

}  // namespace

std::optional<QueryRegion> QueryRegion::of(const std::vector<AnyHitQuery>& anyHit,
                                           const std::vector<FirstStopQuery>& firstStop, double delta,
                                           const double* lo, const double* hi, int cells, bool hostSums) {
  std::vector<Family> fams = familiesOf(anyHit, firstStop, delta);
  if (fams.empty()) return std::nullopt;
  // Part pairs of one group pair that stand in the same relative place (the synthetic engine's
  // units, a CAD model's repeated fasteners) ask the same queries: one copy of each family covers
  // the same cells.
  dropDuplicates(fams);
  // Padding: 1e-8 of the largest magnitude any point, origin or stop distance involved has (the
  // walks pad by 1e-9 of the same, cspace_walk_impl.h's queryPad), so rounding never excludes.
  double S = 0;
  for (int c = 0; c < 3; ++c) S = std::max({S, std::abs(lo[c]), std::abs(hi[c])});
  for (const AnyHitQuery& r : anyHit)
    for (int c = 0; c < 3; ++c) S = std::max(S, std::abs(r.r.o[c]) + std::abs(r.r.T * r.r.p[c]));
  for (const FirstStopQuery& s : firstStop)
    for (int c = 0; c < 3; ++c)
      S = std::max(S, std::abs(s.o[c]) + stopDistance(s.lastStop, delta) * std::abs(s.p[c]));
  const double pad = 1e-8 * S + 1e-300;
  for (Family& f : fams) f.pad(pad);

  QueryRegion g;
  g.families_ = fams.size();
  const int res = std::clamp(cells, 1, 64);
  for (int c = 0; c < 3; ++c) {
    g.lo_[c] = lo[c] - pad;
    g.hi_[c] = hi[c] + pad;
    g.n_[c] = res;
    g.inv_[c] = res / (g.hi_[c] - g.lo_[c]);
  }
  const int nx = g.n_[0], ny = g.n_[1], nz = g.n_[2];
  std::vector<std::uint8_t> reached(static_cast<std::size_t>(nx) * ny * nz, 0);
  double cellSize[3];
  for (int c = 0; c < 3; ++c) cellSize[c] = (g.hi_[c] - g.lo_[c]) / g.n_[c];

  // Octree-like descent over cell ranges with the families still alive there. The first levels
  // run their two halves in parallel (each node's survivors are its children's input, which they
  // only read); below kSerialFrom each subtree is one task with its own scratch: level d + 1 of
  // `alive` holds the survivors of the node at depth d. The halves write disjoint cells, so the
  // grid is the same for any thread count. (The 512-part engine's 11.7 M queries make 470 K
  // families: serial, this was 57 % of its blocking stage.)
  constexpr int kSerialFrom = 6;
  auto nodeBox = [&](const int* b, const int* e, double* c, double* h) {
    for (int a = 0; a < 3; ++a) {
      const double l = g.lo_[a] + b[a] * cellSize[a], u = g.lo_[a] + e[a] * cellSize[a];
      c[a] = 0.5 * (l + u);
      h[a] = 0.5 * (u - l);
    }
  };
  auto survivors = [&](const int* b, const int* e, const std::vector<int>& in, std::vector<int>& out) {
    double c[3], h[3];
    nodeBox(b, e, c, h);
    out.clear();
    for (int k : in)
      if (fams[static_cast<std::size_t>(k)].meets(c, h)) out.push_back(k);
  };
  // A single cell is reached as soon as one family meets it (a third of all tests were there).
  auto anyMeets = [&](const int* b, const int* e, const std::vector<int>& in) {
    double c[3], h[3];
    nodeBox(b, e, c, h);
    for (int k : in)
      if (fams[static_cast<std::size_t>(k)].meets(c, h)) return true;
    return false;
  };
  auto single = [](const int* b, const int* e) { return e[0] - b[0] == 1 && e[1] - b[1] == 1 && e[2] - b[2] == 1; };
  // Splits [b, e) along its longest axis into [b, e1) and [b2, e); false for a single cell.
  auto split = [](const int* b, const int* e, int* e1, int* b2) {
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (e[a] - b[a] > e[axis] - b[axis]) axis = a;
    if (e[axis] - b[axis] == 1) return false;
    const int mid = (b[axis] + e[axis]) / 2;
    for (int a = 0; a < 3; ++a) e1[a] = e[a], b2[a] = b[a];
    e1[axis] = mid;
    b2[axis] = mid;
    return true;
  };
  auto mark = [&](const int* b) { reached[(static_cast<std::size_t>(b[0]) * ny + b[1]) * nz + b[2]] = 1; };
  auto serial = [&](auto&& self, const int* b, const int* e, std::vector<std::vector<int>>& alive, int depth) -> void {
    if (single(b, e)) {
      if (anyMeets(b, e, alive[static_cast<std::size_t>(depth)])) mark(b);
      return;
    }
    std::vector<int>& mine = alive[static_cast<std::size_t>(depth) + 1];
    survivors(b, e, alive[static_cast<std::size_t>(depth)], mine);
    if (mine.empty()) return;
    int e1[3], b2[3];
    if (!split(b, e, e1, b2)) return mark(b);
    self(self, b, e1, alive, depth + 1);
    // The first half reused level depth + 2 onward; level depth + 1 (this node's list) is intact.
    self(self, b2, e, alive, depth + 1);
  };
  auto parallel = [&](auto&& self, const int* b, const int* e, const std::vector<int>& in, int depth) -> void {
    if (depth >= kSerialFrom) {
      std::vector<std::vector<int>> alive(64);
      alive[0] = in;
      return serial(serial, b, e, alive, 0);
    }
    std::vector<int> mine;
    survivors(b, e, in, mine);
    if (mine.empty()) return;
    int e1[3], b2[3];
    if (!split(b, e, e1, b2)) return mark(b);
    tbb::parallel_invoke([&] { self(self, b, e1, mine, depth + 1); }, [&] { self(self, b2, e, mine, depth + 1); });
  };
  std::vector<int> all(fams.size());
  for (std::size_t k = 0; k < fams.size(); ++k) all[k] = static_cast<int>(k);
  const int b0[3] = {0, 0, 0}, e0[3] = {nx, ny, nz};
  parallel(parallel, b0, e0, all, 0);

  g.bits_.assign((reached.size() + 63) / 64, 0);
  for (std::size_t c = 0; c < reached.size(); ++c)
    if (reached[c]) g.bits_[c / 64] |= std::uint64_t{1} << (c % 64);
  std::size_t count = 0;
  for (const std::uint8_t r : reached) count += r;
  if (hostSums) {
    // (n+1)³ prefix counts, one axis at a time (exact integers, so the order does not matter):
    // three sequential passes instead of the eight-term recurrence per cell.
    const std::size_t sy = static_cast<std::size_t>(nz + 1), sx = static_cast<std::size_t>(ny + 1) * sy;
    g.sum_.assign(static_cast<std::size_t>(nx + 1) * sx, 0);
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        const std::uint8_t* in = &reached[(static_cast<std::size_t>(i) * ny + j) * nz];
        std::uint32_t* row = &g.sum_[(i + 1) * sx + (j + 1) * sy];
        for (int k = 0; k < nz; ++k) row[k + 1] = row[k] + in[k];
      }
    for (int i = 1; i <= nx; ++i)
      for (int j = 1; j <= ny; ++j) {
        std::uint32_t* row = &g.sum_[i * sx + j * sy];
        const std::uint32_t* prev = row - sy;
        for (int k = 1; k <= nz; ++k) row[k] += prev[k];
      }
    for (int i = 1; i <= nx; ++i) {
      std::uint32_t* plane = &g.sum_[i * sx];
      const std::uint32_t* prev = plane - sx;
      for (std::size_t c = 0; c < sx; ++c) plane[c] += prev[c];
    }
  }
  g.reached_ = static_cast<double>(count) / static_cast<double>(reached.size());
  return g;
}

}  // namespace dismantle::cspace
