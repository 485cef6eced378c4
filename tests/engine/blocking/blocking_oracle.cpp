#include "blocking_oracle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace dismantle::test {
namespace {

using LD = long double;
struct V3 {
  LD x, y, z;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(LD s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
LD dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V3 unit(V3 a) { return (1 / std::sqrt(dot(a, a))) * a; }
V3 fromVec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

struct P2 {
  LD u, v;
};
LD cross2(P2 o, P2 a, P2 b) { return (a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u); }

// A triangle projected along d: 2D vertices, and depth (ray parameter) as an affine function.
struct ProjTri {
  std::array<P2, 3> p;
  LD ulo, uhi, vlo, vhi;
  V3 n;
  LD nd, c;  // plane n·X = c, nd = n·d
};

struct Frame {
  V3 d, e1, e2;
};

Frame frameFor(V3 d) {
  d = unit(d);
  V3 t = std::abs(d.x) < 0.6 ? V3{1, 0, 0} : V3{0, 1, 0};
  V3 e1 = unit(cross(d, t));
  return {d, e1, cross(d, e1)};
}

bool project(const Frame& f, V3 a, V3 b, V3 c, ProjTri& out) {
  out.n = cross(b - a, c - a);
  const LD len = std::sqrt(dot(out.n, out.n));
  if (len == 0) return false;
  out.nd = dot(out.n, f.d);
  if (std::abs(out.nd) < 1e-9L * len) return false;  // parallel to the ray: see the header
  out.c = dot(out.n, a);
  const V3 q[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) out.p[k] = {dot(q[k], f.e1), dot(q[k], f.e2)};
  if (cross2(out.p[0], out.p[1], out.p[2]) < 0) std::swap(out.p[1], out.p[2]);
  out.ulo = std::min({out.p[0].u, out.p[1].u, out.p[2].u});
  out.uhi = std::max({out.p[0].u, out.p[1].u, out.p[2].u});
  out.vlo = std::min({out.p[0].v, out.p[1].v, out.p[2].v});
  out.vhi = std::max({out.p[0].v, out.p[1].v, out.p[2].v});
  return true;
}

// Ray parameter of the point of T's plane above the 2D point x (X + λ·d on the plane).
LD depth(const Frame& f, const ProjTri& t, P2 x) {
  const V3 X = x.u * f.e1 + x.v * f.e2;
  return (t.c - dot(t.n, X)) / t.nd;
}

// Closed convex clipping of triangle a's projection by triangle b's (both counter-clockwise).
std::vector<P2> clip(const ProjTri& a, const ProjTri& b) {
  std::vector<P2> poly(a.p.begin(), a.p.end());
  for (int e = 0; e < 3 && !poly.empty(); ++e) {
    const P2 q0 = b.p[e], q1 = b.p[(e + 1) % 3];
    std::vector<P2> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const P2 s = poly[i], t = poly[(i + 1) % poly.size()];
      const LD cs = cross2(q0, q1, s), ct = cross2(q0, q1, t);
      if (cs >= 0) out.push_back(s);
      if ((cs > 0 && ct < 0) || (cs < 0 && ct > 0)) {
        const LD w = cs / (cs - ct);
        out.push_back({s.u + w * (t.u - s.u), s.v + w * (t.v - s.v)});
      }
    }
    poly.swap(out);
  }
  return poly;
}

struct Ray {
  bool hit = false;
  LD first = std::numeric_limits<LD>::infinity();  // first contact parameter
};

Ray castRay(const std::vector<V3>& aTris, const std::vector<V3>& bTris, V3 shift, V3 d) {
  const Frame f = frameFor(d);
  std::vector<ProjTri> pa, pb;
  ProjTri t;
  for (std::size_t k = 0; k < aTris.size(); k += 3)
    if (project(f, aTris[k] + shift, aTris[k + 1] + shift, aTris[k + 2] + shift, t)) pa.push_back(t);
  for (std::size_t k = 0; k < bTris.size(); k += 3)
    if (project(f, bTris[k], bTris[k + 1], bTris[k + 2], t)) pb.push_back(t);
  const LD scale = std::sqrt(dot(d, d));
  Ray r;
  for (const ProjTri& x : pa)
    for (const ProjTri& y : pb) {
      if (x.uhi < y.ulo || y.uhi < x.ulo || x.vhi < y.vlo || y.vhi < x.vlo) continue;
      const std::vector<P2> poly = clip(x, y);
      if (poly.empty()) continue;
      LD lo = std::numeric_limits<LD>::infinity(), hi = -lo;
      for (const P2& q : poly) {
        const LD diff = (depth(f, y, q) - depth(f, x, q)) / scale;
        lo = std::min(lo, diff);
        hi = std::max(hi, diff);
      }
      if (hi > 0) {
        r.hit = true;
        r.first = std::min(r.first, std::max(lo, LD(0)));
      }
    }
  return r;
}

std::vector<V3> worldTriangles(const Assembly& as, const StaticInfo& info, int part, const Vec3& shift) {
  const Mesh& m = info.shrunkShapes[as.parts[part].group];
  std::vector<V3> out;
  for (const Tri& t : m.triangles)
    for (auto k : t) out.push_back(fromVec(m.vertices[k]) + fromVec(shift));
  return out;
}

}  // namespace

OracleActions oracleBlocking(const Assembly& as, const StaticInfo& info, int a) {
  const int np = static_cast<int>(as.parts.size());
  const PartActions& acts = info.actions[a];
  const int res = info.params.res, n = info.params.stops;
  const LD h = std::tan(static_cast<LD>(info.params.fovDeg) * 3.14159265358979323846L / 360);
  OracleActions out;
  out.masks.assign(acts.singular.size(), std::vector<SampleMask>(np, 0));
  out.first.assign(acts.dual.size(), std::vector<int>(np, -1));
  out.secondary.assign(acts.dual.size(), std::vector<std::vector<bool>>(np, std::vector<bool>(n, false)));
  // Relative frame of the pair: A at a + o with o = t_A − t_B (rounded once, as the SPEC says), B at b.
  for (int b = 0; b < np; ++b) {
    if (b == a) continue;
    const Vec3 o = as.parts[a].offset - as.parts[b].offset;
    const std::vector<V3> ta = worldTriangles(as, info, a, o);
    const std::vector<V3> tb = worldTriangles(as, info, b, Vec3::Zero());
    for (std::size_t k = 0; k < acts.singular.size(); ++k) {
      const V3 d = fromVec(acts.singular[k].dir);
      // SPEC §3.6: e = world axis least aligned with d (lowest index on ties), u = e×d, w = d×u
      int e = 0;
      const LD comps[3] = {std::abs(d.x), std::abs(d.y), std::abs(d.z)};
      for (int c = 1; c < 3; ++c)
        if (comps[c] < comps[e]) e = c;
      const V3 ev = e == 0 ? V3{1, 0, 0} : (e == 1 ? V3{0, 1, 0} : V3{0, 0, 1});
      const V3 u = unit(cross(ev, d));
      const V3 w = cross(d, u);
      for (int j = 0; j < res; ++j)
        for (int i = 0; i < res; ++i) {
          const LD si = h * ((2 * i + 1) / LD(res) - 1), sj = h * ((2 * j + 1) / LD(res) - 1);
          const V3 dir = unit(d + si * u + sj * w);
          if (castRay(ta, tb, {0, 0, 0}, dir).hit) out.masks[k][b] |= SampleMask{1} << (j * res + i);
        }
    }
    for (std::size_t k = 0; k < acts.dual.size(); ++k) {
      const V3 p = fromVec(acts.dual[k].primary), s = fromVec(acts.dual[k].secondary);
      const Ray pr = castRay(ta, tb, {0, 0, 0}, p);
      if (pr.hit) {
        for (int q = 1; q < n; ++q)
          if (static_cast<LD>(static_cast<double>(q) * info.delta) >= pr.first) {
            out.first[k][b] = q;
            break;
          }
      }
      for (int q = 0; q < n; ++q) {
        const LD T = static_cast<double>(q) * info.delta;
        out.secondary[k][b][q] = castRay(ta, tb, T * p, s).hit;
      }
    }
  }
  return out;
}

}  // namespace dismantle::test
