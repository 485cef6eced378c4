#pragma once
// The two BVH walks of a C-space obstacle's ray queries (§4.1.5.2), shared by CSpaceObject (CPU
// reference) and the CUDA kernels (DISMANTLE_HD, plain data only): any-hit for singular samples
// and secondary stops, first-blocked-stop for dual primaries. Both are parametrised by the
// primitive tests (`Tests`): the exact ones, or the filter-only ones of ray_primitive_impl.h that
// may answer kUndecided, so one algorithm serves the reference and the GPU's two passes.
//
// A different tree or visiting order never changes an answer: any-hit is "some primitive is
// hit", the first blocked stop a minimum over primitives. Node boxes are rounded, so every slab
// test is padded (queryPad) enough to cover the rounding.
#include <cmath>
#include <cstdint>

#include "engine/core/hd.h"
#include "engine/preprocess/cspace/ray_primitive_impl.h"

namespace dismantle::cspace {

// One closed C-space triangle with vertices b[i] − a[i] (vertex indices into B's and A's meshes).
struct CPrim {
  std::uint32_t b[3];
  std::uint32_t a[3];
  std::int32_t dropAxis;
};

struct BvhNode {
  double lo[3], hi[3];
  std::int32_t left = -1;  // inner node: children left and right
  std::int32_t right = -1;
  std::int32_t first = 0;  // leaf: prims[first, first + count)
  std::int32_t count = 0;
};

// An obstacle as the walks read it.
struct ObstacleView {
  const BvhNode* nodes = nullptr;  // nullptr (or empty) when there are no primitives
  const CPrim* prims = nullptr;    // leaf order
  const double* xyzA = nullptr;    // A's representative, 3 doubles per vertex
  const double* xyzB = nullptr;
  double scale = 0;                // max |coordinate| of both representatives
};

// Answer of a filtered first-blocked-stop walk that needs the exact one.
constexpr int kStopUndecided = -2;

DISMANTLE_HD inline TriPoints pointsOf(const ObstacleView& v, const CPrim& p) {
  TriPoints t;
  for (int i = 0; i < 3; ++i) {
    t.b[i] = v.xyzB + 3 * static_cast<std::size_t>(p.b[i]);
    t.a[i] = v.xyzA + 3 * static_cast<std::size_t>(p.a[i]);
  }
  t.dropAxis = p.dropAxis;
  return t;
}

// The padded slab test; tEnter is where the ray enters the padded box.
DISMANTLE_HD inline bool rayEntersNode(const BvhNode& nd, const double* ro, const double* d, double tMax, double pad,
                                       double& tEnter) {
  double tmin = 0, tmax = tMax;
  for (int c = 0; c < 3; ++c) {
    const double l = nd.lo[c] - pad, h = nd.hi[c] + pad;
    if (d[c] == 0) {
      if (ro[c] < l || ro[c] > h) return false;
      continue;
    }
    double t1 = (l - ro[c]) / d[c], t2 = (h - ro[c]) / d[c];
    if (t1 > t2) {
      const double x = t1;
      t1 = t2;
      t2 = x;
    }
    tmin = tmin > t1 ? tmin : t1;
    tmax = tmax < t2 ? tmax : t2;
    if (tmin > tmax) return false;
  }
  tEnter = tmin;
  return true;
}

// Box padding for a query from r: covers every rounding of the node tests (1e-9 relative).
DISMANTLE_HD inline double queryPad(double scale, const RayOrigin& r) {
  double m = scale;
  for (int c = 0; c < 3; ++c) {
    const double v = fabs(r.o[c]) + fabs(r.T * r.p[c]);
    m = m > v ? m : v;
  }
  return 1e-9 * (2 * scale + m) + 1e-300;
}

// The exact primitive tests, inline (the CPU's; the GPU calls them out of line, see gpu/).
struct ExactTests {
  DISMANTLE_HD static int ray(const TriPoints& t, const RayOrigin& r, const double* d) {
    return openRayHitsTriangle(t, r, d) ? 1 : 0;
  }
  DISMANTLE_HD static int segment(const TriPoints& t, const double* o, const double* p, double T) {
    return segmentHitsTriangle(t, o, p, T) ? 1 : 0;
  }
};

// The filter-only tests: 0, 1 or kUndecided, no expansion arithmetic.
struct FilteredTests {
  DISMANTLE_HD static int ray(const TriPoints& t, const RayOrigin& r, const double* d) {
    return openRayHitsTriangleFiltered(t, r, d);
  }
  DISMANTLE_HD static int segment(const TriPoints& t, const double* o, const double* p, double T) {
    return segmentHitsTriangleFiltered(t, o, p, T);
  }
};

constexpr int kWalkStack = 96;  // the trees split by count: depth ≤ log2(primitives / 4) + 2

// The open ray {r + t·d : t > 0} against the obstacle: 1 (some primitive is hit), 0, or
// kUndecided (filtered tests: none decided as hit, some undecided). A hit anywhere decides.
template <class Tests>
DISMANTLE_HD inline int anyHitWalk(const ObstacleView& v, const RayOrigin& r, const double* d) {
  if (!v.nodes) return 0;
  const double pad = queryPad(v.scale, r);
  double ro[3];
  for (int c = 0; c < 3; ++c) ro[c] = r.o[c] + r.T * r.p[c];
  bool undecided = false;
  int stack[kWalkStack];
  int sp = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const BvhNode& nd = v.nodes[stack[--sp]];
    double tEnter = 0;
    if (!rayEntersNode(nd, ro, d, HUGE_VAL, pad, tEnter)) continue;
    if (nd.count > 0) {
      for (int k = nd.first; k < nd.first + nd.count; ++k) {
        const int h = Tests::ray(pointsOf(v, v.prims[k]), r, d);
        if (h == 1) return 1;
        undecided = undecided || h == kUndecided;
      }
    } else {
      stack[sp++] = nd.left;
      stack[sp++] = nd.right;
    }
  }
  return undecided ? kUndecided : 0;
}

// Smallest k in [1, lastStop] such that {o + t·p : 0 < t <= stopDistance(k)} meets the obstacle;
// -1 when there is none; kStopUndecided as soon as a filtered test it needs is undecided.
// Near-first traversal with a shrinking bound: a node is entered only if the ray can reach it
// before the current best stop, and each primitive's own first blocked stop is searched from the
// rounded hit parameter (a guess; every step is the segment test, monotone in k).
template <class Tests>
DISMANTLE_HD inline int firstBlockedStopWalk(const ObstacleView& v, const double* o, const double* p, double delta,
                                             int lastStop) {
  if (!v.nodes || lastStop < 1) return -1;
  RayOrigin r0;
  for (int c = 0; c < 3; ++c) r0.o[c] = o[c], r0.p[c] = p[c];
  r0.T = 0;
  const double tLast = stopDistance(lastStop, delta);
  const double pad = queryPad(v.scale, r0) + 1e-9 * tLast;
  auto reach = [&](int upper) { return stopDistance(upper, delta) * (1 + 1e-9) + pad; };
  bool undecided = false;
  auto hits = [&](const TriPoints& tp, int k) {  // the segment test at stop k
    const int h = Tests::segment(tp, o, p, stopDistance(k, delta));
    undecided = undecided || h == kUndecided;
    return h == 1;
  };
  int upper = lastStop;  // only stops <= upper can still lower the answer
  int best = -1;
  struct Item {
    int node;
    double tEnter;
  };
  Item stack[kWalkStack];
  int sp = 0;
  double t0 = 0;
  if (!rayEntersNode(v.nodes[0], o, p, reach(upper), pad, t0)) return -1;
  stack[sp++] = {0, t0};
  while (sp > 0 && upper >= 1) {
    const Item it = stack[--sp];
    if (it.tEnter > reach(upper)) continue;
    const BvhNode& nd = v.nodes[it.node];
    if (nd.count == 0) {
      double tl = 0, tr = 0;
      const bool hl = rayEntersNode(v.nodes[nd.left], o, p, reach(upper), pad, tl);
      const bool hr = rayEntersNode(v.nodes[nd.right], o, p, reach(upper), pad, tr);
      if (hl && hr) {
        const bool leftFirst = tl <= tr;
        stack[sp++] = leftFirst ? Item{nd.right, tr} : Item{nd.left, tl};
        stack[sp++] = leftFirst ? Item{nd.left, tl} : Item{nd.right, tr};
      } else if (hl) {
        stack[sp++] = {nd.left, tl};
      } else if (hr) {
        stack[sp++] = {nd.right, tr};
      }
      continue;
    }
    for (int k = nd.first; k < nd.first + nd.count && upper >= 1; ++k) {
      const TriPoints tp = pointsOf(v, v.prims[k]);
      const int forward = Tests::ray(tp, r0, p);
      if (forward == kUndecided) return kStopUndecided;
      if (forward == 0) continue;
      const bool atUpper = hits(tp, upper);
      if (undecided) return kStopUndecided;
      if (!atUpper) continue;
      // smallest k in [1, upper] whose segment hits; the segment test is monotone in k
      int lo = 1, hi = upper;  // invariant: hi hits; every stop below lo misses
      const double t = approxHitParameter(tp, r0, p) / delta;
      if (t > 0 && t < upper) {
        const int ceiled = static_cast<int>(ceil(t));
        const int g = ceiled > 1 ? ceiled : 1;
        if (g < hi) {
          if (hits(tp, g)) {
            hi = g;
            if (g - 1 >= lo && !hits(tp, g - 1))
              lo = g;
            else
              hi = lo > g - 1 ? lo : g - 1;
          } else {
            lo = g + 1;
          }
        }
      }
      while (lo < hi && !undecided) {
        const int mid = (lo + hi) / 2;
        if (hits(tp, mid))
          hi = mid;
        else
          lo = mid + 1;
      }
      if (undecided) return kStopUndecided;
      best = lo;
      upper = best - 1;
    }
  }
  return best;
}

}  // namespace dismantle::cspace
