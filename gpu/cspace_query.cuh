#pragma once
// Device-side C-space queries: the CPU reference's own walks (cspace_walk_impl.h) over the
// obstacle's own BVH (CSpaceObject::nodes()), so the device asks exactly the CPU's questions.
//
// Each query is asked twice at most. First with the *filtered* tests (ray_primitive_impl.h,
// Eval::FilterOnly): doubles with error bounds only, so the kernels need no expansion
// temporaries and run with small frames. A query that meets a sign they cannot decide answers
// "undecided"; only those are asked again with the exact tests by a second, heavy kernel over the
// compacted list. Every decided answer is the exact one, so the results equal the CPU's bit for
// bit whatever the split.
#include "engine/preprocess/cspace/cspace_walk_impl.h"

namespace dismantle::gpu {

using DevJob = cspace::ObstacleView;  // one obstacle, pointers into device memory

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

// The exact fallbacks need ~120 KB of local memory per thread, and the device reserves local
// memory for every thread it can hold at once: calling each test out of line keeps one test's
// frame per thread (inlined, the first-stop kernel's frame did not fit the H100's memory).
__device__ __noinline__ bool devOpenRayHits(const cspace::TriPoints& t, const cspace::RayOrigin& r, const double* d) {
  return cspace::openRayHitsTriangle(t, r, d);
}

__device__ __noinline__ bool devPointInClosed(const cspace::TriPoints& t, const cspace::RayOrigin& r) {
  return cspace::pointInClosedTriangle(t, r);
}

// cspace::ExactTests with the out-of-line tests (segmentHitsTriangle composed of them).
struct DevExactTests {
  __device__ static int ray(const cspace::TriPoints& t, const cspace::RayOrigin& r, const double* d) {
    return devOpenRayHits(t, r, d) ? 1 : 0;
  }
  __device__ static int segment(const cspace::TriPoints& t, const double* o, const double* p, double T) {
    const cspace::detail::SegmentRays s(o, p, T);
    if (!devOpenRayHits(t, s.r0, p)) return 0;
    return devOpenRayHits(t, s.rT, s.back) || devPointInClosed(t, s.rT) ? 1 : 0;
  }
};

}  // namespace dismantle::gpu
