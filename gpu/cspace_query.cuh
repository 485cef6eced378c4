#pragma once
// Device-side C-space queries over a flat BVH (flat_bvh.h): the same decisions as
// CSpaceObject::anyHit / firstBlockedStop, with the same conservative node padding.
#include <math_constants.h>

#include "engine/preprocess/cspace/cspace_object.h"
#include "engine/preprocess/cspace/ray_primitive_impl.h"
#include "gpu/flat_bvh.h"

namespace dismantle::gpu {

// One obstacle as the kernels see it.
struct DevJob {
  const FlatNode* nodes;  // nullptr when the obstacle has no primitives
  const FlatPrim* prims;
  const double* xyzA;     // A's representative, 3 doubles per vertex
  const double* xyzB;
  double scale;           // max |coordinate| of both representatives
};

struct DevAnyHit {
  cspace::RayOrigin r;
  double d[3];
  int job;
  int pad_;
};

struct DevFirstStop {
  double o[3];
  double p[3];
  int lastStop;
  int job;
};

__device__ inline cspace::TriPoints devPoints(const DevJob& j, const FlatPrim& p) {
  cspace::TriPoints t;
  for (int i = 0; i < 3; ++i) {
    t.b[i] = j.xyzB + 3 * static_cast<std::size_t>(p.b[i]);
    t.a[i] = j.xyzA + 3 * static_cast<std::size_t>(p.a[i]);
  }
  t.dropAxis = p.dropAxis;
  return t;
}

__device__ inline bool devRayMayHitNode(const FlatNode& nd, const double* ro, const double* d, double tMax, double pad) {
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
  return true;
}

// The CPU reference's padding for a query from r (1e-9 relative to every magnitude involved).
__device__ inline double devQueryPad(double scale, const cspace::RayOrigin& r) {
  double m = scale;
  for (int c = 0; c < 3; ++c) {
    const double v = fabs(r.o[c]) + fabs(r.T * r.p[c]);
    m = m > v ? m : v;
  }
  return 1e-9 * (2 * scale + m) + 1e-300;
}

// The exact fallbacks of the primitive tests need large expansion temporaries (tens of KB of
// local memory), and the device reserves local memory for every thread it can hold at once.
// Calling each test out of line keeps one test's frame per thread instead of the sum of all the
// inlined copies (the first-stop kernel's inlined frame did not fit the H100's memory).
__device__ __noinline__ bool devOpenRayHits(const cspace::TriPoints& t, const cspace::RayOrigin& r, const double* d) {
  return cspace::openRayHitsTriangle(t, r, d);
}

__device__ __noinline__ bool devPointInClosed(const cspace::TriPoints& t, const cspace::RayOrigin& r) {
  return cspace::pointInClosedTriangle(t, r);
}

// segmentHitsTriangle (ray_primitive_impl.h) composed of the out-of-line tests: the open forward
// ray from o meets the triangle, and the closed backward ray from o + T·p does too.
__device__ inline bool devSegmentHits(const cspace::TriPoints& t, const double* o, const double* p, double T) {
  cspace::RayOrigin r0, rT;
  double back[3];
  for (int c = 0; c < 3; ++c) {
    r0.o[c] = rT.o[c] = o[c];
    r0.p[c] = rT.p[c] = p[c];
    back[c] = -p[c];
  }
  r0.T = 0;
  rT.T = T;
  if (!devOpenRayHits(t, r0, p)) return false;
  return devOpenRayHits(t, rT, back) || devPointInClosed(t, rT);
}

constexpr int kStackDepth = 64;  // median-split trees are at most log2(count) + 1 deep

__device__ inline bool devAnyHit(const DevJob& j, const cspace::RayOrigin& r, const double* d) {
  if (!j.nodes) return false;
  const double pad = devQueryPad(j.scale, r);
  double ro[3];
  for (int c = 0; c < 3; ++c) ro[c] = r.o[c] + r.T * r.p[c];
  int stack[kStackDepth];
  int sp = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const FlatNode& nd = j.nodes[stack[--sp]];
    if (!devRayMayHitNode(nd, ro, d, CUDART_INF, pad)) continue;
    if (nd.count > 0) {
      for (int k = nd.first; k < nd.first + nd.count; ++k)
        if (devOpenRayHits(devPoints(j, j.prims[k]), r, d)) return true;
    } else {
      stack[sp++] = nd.left;
      stack[sp++] = nd.left + 1;
    }
  }
  return false;
}

// Smallest k in [1, lastStop] whose primary segment (0, kΔ] meets C, -1 if none: the minimum over
// primitives of each one's first blocked stop (a binary search, segments grow with k).
__device__ inline int devFirstBlockedStop(const DevJob& j, const double* o, const double* p, double delta, int lastStop) {
  if (!j.nodes || lastStop < 1) return -1;
  cspace::RayOrigin r0;
  for (int c = 0; c < 3; ++c) r0.o[c] = o[c], r0.p[c] = p[c];
  r0.T = 0;
  const double tLast = cspace::stopDistance(lastStop, delta);
  const double pad = devQueryPad(j.scale, r0) + 1e-9 * tLast;
  const double tMax = tLast * (1 + 1e-9) + pad;
  int best = -1;
  int stack[kStackDepth];
  int sp = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const FlatNode& nd = j.nodes[stack[--sp]];
    if (!devRayMayHitNode(nd, o, p, tMax, pad)) continue;
    if (nd.count > 0) {
      for (int k = nd.first; k < nd.first + nd.count; ++k) {
        const int upper = best < 0 ? lastStop : best - 1;
        if (upper < 1) return best;  // 1 is the smallest possible answer
        const cspace::TriPoints tp = devPoints(j, j.prims[k]);
        if (!devSegmentHits(tp, o, p, cspace::stopDistance(upper, delta))) continue;
        int lo = 1, hi = upper;
        while (lo < hi) {
          const int mid = (lo + hi) / 2;
          if (devSegmentHits(tp, o, p, cspace::stopDistance(mid, delta)))
            hi = mid;
          else
            lo = mid + 1;
        }
        best = lo;
      }
    } else {
      stack[sp++] = nd.left;
      stack[sp++] = nd.left + 1;
    }
  }
  return best;
}

}  // namespace dismantle::gpu
