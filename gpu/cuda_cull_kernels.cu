// The culling kernels (cuda_cull_kernels.h): CSpaceObject::build's scans, one candidate per thread
// and kPerBlock faces or edges of one side per block, the host's rules in their filtered form.
#include "gpu/cuda_cull_kernels.h"

#include "engine/preprocess/cspace/candidate_rules_impl.h"
#include "engine/preprocess/cspace/culling_impl.h"
#include "engine/preprocess/cspace/face_edge_sign.h"
#include "gpu/cuda_check.h"

namespace dismantle::gpu {
namespace {

using cspace::FaceData;

__device__ int segmentOf(const Segment* segs, int n) {
  int lo = 0, hi = n - 1;  // the last segment whose firstBlock <= blockIdx.x
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (segs[mid].firstBlock <= blockIdx.x) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

// The block's segment, found by its first thread and shared with the others.
__device__ Segment blockSegment(const Segment* segs, int n) {
  __shared__ int index;
  if (threadIdx.x == 0) index = segmentOf(segs, n);
  __syncthreads();
  return segs[index];
}

// The exact drop-axis choice out of line: its expansions stay off the culling loops' frames.
__device__ __noinline__ int dropAxisOf(const double* xyzB, const double* xyzA, const CPrim& p) {
  return cspace::chooseDropAxis(xyzB + 3 * std::size_t{p.b[0]}, xyzB + 3 * std::size_t{p.b[1]},
                                xyzB + 3 * std::size_t{p.b[2]}, xyzA + 3 * std::size_t{p.a[0]},
                                xyzA + 3 * std::size_t{p.a[1]}, xyzA + 3 * std::size_t{p.a[2]});
}

__device__ void emit(const Output& out, int job, CPrim p, const double* xyzB, const double* xyzA) {
  p.dropAxis = dropAxisOf(xyzB, xyzA, p);
  if (p.dropAxis < 0) return;  // zero area: covered by its neighbours' closures (as on the host)
  const unsigned long long k = atomicAdd(out.count, 1ull);
  atomicAdd(out.jobCount + job, 1u);
  if (k < out.capacity) {
    out.prims[k] = p;
    out.jobOf[k] = static_cast<std::uint32_t>(job);
  }
}

// May a query of the job reach a primitive b − a with b in [bLo, bHi] and a in [aLo, aHi]?
__device__ bool reachable(const DevBuildJob& j, const double* bLo, const double* bHi, const double* aLo,
                          const double* aHi) {
  if (!j.hasRegion) return true;
  const double lo[3] = {bLo[0] - aHi[0], bLo[1] - aHi[1], bLo[2] - aHi[2]};
  const double hi[3] = {bHi[0] - aLo[0], bHi[1] - aLo[1], bHi[2] - aLo[2]};
  return j.region.mayMeet(lo, hi);
}

// The prefix sums of a job's region (RegionGrid::at: the reached cells in [0, i) × [0, j) × [0, k)),
// one block per job: each entry its cell's bit, then running sums along k, j and i.
__global__ void prefixSumKernel(const DevBuildJob* jobs, const int* regionJobs) {
  const RegionGrid& g = jobs[regionJobs[blockIdx.x]].region;
  std::uint32_t* sum = const_cast<std::uint32_t*>(g.sum);  // this job's part of the builder's buffer
  const int nx = g.n[0] + 1, ny = g.n[1] + 1, nz = g.n[2] + 1;
  auto idx = [&](int i, int j, int k) { return (static_cast<std::size_t>(i) * ny + j) * nz + k; };
  const std::size_t total = static_cast<std::size_t>(nx) * ny * nz;
  for (std::size_t e = threadIdx.x; e < total; e += blockDim.x) {
    const int k = static_cast<int>(e % nz), j = static_cast<int>(e / nz % ny), i = static_cast<int>(e / nz / ny);
    sum[e] = (i > 0 && j > 0 && k > 0 && g.bit(i - 1, j - 1, k - 1)) ? 1u : 0u;
  }
  __syncthreads();
  for (int r = threadIdx.x; r < nx * ny; r += blockDim.x)  // along k
    for (int k = 1; k < nz; ++k) sum[idx(r / ny, r % ny, k)] += sum[idx(r / ny, r % ny, k - 1)];
  __syncthreads();
  for (int r = threadIdx.x; r < nx * nz; r += blockDim.x)  // along j
    for (int j = 1; j < ny; ++j) sum[idx(r / nz, j, r % nz)] += sum[idx(r / nz, j - 1, r % nz)];
  __syncthreads();
  for (int r = threadIdx.x; r < ny * nz; r += blockDim.x)  // along i
    for (int i = 1; i < nx; ++i) sum[idx(i, r / nz, r % nz)] += sum[idx(i - 1, r / nz, r % nz)];
}

struct FaceSlot {
  FaceData fd;
  double negN[3];
  double lo[3], hi[3];
  std::uint32_t v[3];
  int active;
  int capTest;
};

// face(X) ⊕ vertex(−Y), CSpaceObject::build's face–vertex scan: kPerBlock faces of X per block,
// Y's vertices over the threads.
__global__ void faceVertexKernel(const Segment* segs, int nSegs, const DevTopo* topo, const DevBuildJob* jobs,
                                 Output out) {
  // Raw storage: shared variables cannot have constructors (FaceData initialises its members).
  __shared__ alignas(FaceSlot) unsigned char storage[kPerBlock * sizeof(FaceSlot)];
  FaceSlot* faces = reinterpret_cast<FaceSlot*>(storage);
  const Segment sg = blockSegment(segs, nSegs);
  const DevBuildJob& J = jobs[sg.job];
  const DevTopo& X = topo[sg.xIsB ? J.gb : J.ga];
  const DevTopo& Y = topo[sg.xIsB ? J.ga : J.gb];
  const std::uint32_t f0 = (blockIdx.x - sg.firstBlock) * kPerBlock;
  if (threadIdx.x < kPerBlock) {
    FaceSlot& s = faces[threadIdx.x];
    const std::uint32_t fi = f0 + threadIdx.x;
    s.active = fi < X.triangles;
    if (s.active) {
      const Tri f = X.tris[fi];
      for (int i = 0; i < 3; ++i) s.v[i] = f[i];
      const double* p[3] = {X.xyz + 3 * std::size_t{f[0]}, X.xyz + 3 * std::size_t{f[1]}, X.xyz + 3 * std::size_t{f[2]}};
      for (int c = 0; c < 3; ++c) {
        s.lo[c] = fmin(p[0][c], fmin(p[1][c], p[2][c]));
        s.hi[c] = fmax(p[0][c], fmax(p[1][c], p[2][c]));
      }
      // No primitive of this face can be reached: its candidates are skipped (as on the host).
      s.active = sg.xIsB ? reachable(J, s.lo, s.hi, Y.lo, Y.hi) : reachable(J, Y.lo, Y.hi, s.lo, s.hi);
      s.fd = cspace::faceData<false>(p[0], p[1], p[2]);
      const double* n = X.faceNormal + 3 * std::size_t{fi};
      for (int c = 0; c < 3; ++c) s.negN[c] = -n[c];
      s.capTest = J.cull && (n[0] != 0 || n[1] != 0 || n[2] != 0);
    }
  }
  __syncthreads();
  const CapReach* reach = J.doCull ? Y.vertexReach : Y.surfaceVertexReach;
  for (std::uint32_t y = threadIdx.x; y < Y.vertices; y += blockDim.x) {
    const double* yv = Y.xyz + 3 * std::size_t{y};
    const std::uint32_t nb = Y.nbrStart[y], ne = Y.nbrStart[y + 1];
    for (int k = 0; k < kPerBlock; ++k) {
      const FaceSlot& s = faces[k];
      if (!s.active) continue;
      if (s.capTest && !reach[y].mayHold(s.negN)) continue;
      if (J.doCull && !cspace::rule1Keeps<false>(X.orientation, s.fd, Y.xyz, Y.nbr, nb, ne, y)) continue;
      if (J.surfaceCull && !cspace::surfaceRule1Keeps<false>(s.fd, Y.xyz, Y.nbr, nb, ne, y)) continue;
      if (!(sg.xIsB ? reachable(J, s.lo, s.hi, yv, yv) : reachable(J, yv, yv, s.lo, s.hi))) continue;
      CPrim p;
      for (int i = 0; i < 3; ++i) {
        p.b[i] = sg.xIsB ? s.v[i] : y;
        p.a[i] = sg.xIsB ? y : s.v[i];
      }
      if (sg.xIsB) emit(out, sg.job, p, X.xyz, Y.xyz);
      else emit(out, sg.job, p, Y.xyz, X.xyz);
    }
  }
}

struct EdgeSlot {
  CapReach cap;
  double lo[3], hi[3];
  std::uint32_t v0, v1, w0, w1;
  int active;
};

// A's edge ia as both edge scans test it: inactive when rule 3 or the region rules it out.
__device__ EdgeSlot edgeSlotOf(const DevBuildJob& J, const DevTopo& A, const DevTopo& B, std::uint32_t ia) {
  EdgeSlot s;
  s.active = ia < A.edgeCount;
  if (!s.active) return s;
  const TopoEdge ea = A.edges[ia];
  s.v0 = ea.v0, s.v1 = ea.v1, s.w0 = ea.w0, s.w1 = ea.w1;
  const double* p0 = A.xyz + 3 * std::size_t{ea.v0};
  const double* p1 = A.xyz + 3 * std::size_t{ea.v1};
  for (int c = 0; c < 3; ++c) s.lo[c] = fmin(p0[c], p1[c]), s.hi[c] = fmax(p0[c], p1[c]);
  s.active = !(J.doCull && ea.reflex) && reachable(J, B.lo, B.hi, s.lo, s.hi);  // rule 3, region
  if (J.cull) s.cap = J.doCull ? A.edgeReach[ia] : A.surfaceEdgeReach[ia];
  return s;
}

// B's edge ib as the scans test it against A's: skip when rule 3 rules it out.
struct BEdge {
  TopoEdge e;
  CapReach cap;
  const double *b0, *b1;
  double lo[3], hi[3];
  bool skip;
};
__device__ BEdge bEdgeOf(const DevBuildJob& J, const DevTopo& B, std::uint32_t ib) {
  BEdge b;
  b.e = B.edges[ib];
  b.skip = J.doCull && b.e.reflex;  // rule 3
  b.cap = J.cull ? (J.doCull ? B.edgeReach[ib] : B.surfaceEdgeReach[ib]) : CapReach{};
  b.b0 = B.xyz + 3 * std::size_t{b.e.v0};
  b.b1 = B.xyz + 3 * std::size_t{b.e.v1};
  for (int c = 0; c < 3; ++c) b.lo[c] = fmin(b.b0[c], b.b1[c]), b.hi[c] = fmax(b.b0[c], b.b1[c]);
  return b;
}

// One candidate pair, the host's edge scan's tests in order; a kept pair gives the
// parallelogram's two triangles.
__device__ void testEdgePair(const Output& out, int job, const DevBuildJob& J, const DevTopo& A, const DevTopo& B,
                             const EdgeSlot& s, const BEdge& b) {
  if (!s.active || b.skip) return;
  if (J.cull && cspace::capsApart(s.cap, b.cap)) return;  // arcs (wedges) cannot meet
  if (!reachable(J, b.lo, b.hi, s.lo, s.hi)) return;
  if (J.cull && !cspace::edgeEdgeMayContributeFast<false>(
                    A.xyz + 3 * std::size_t{s.v0}, A.xyz + 3 * std::size_t{s.v1}, A.xyz + 3 * std::size_t{s.w0},
                    A.xyz + 3 * std::size_t{s.w1}, b.b0, b.b1, B.xyz + 3 * std::size_t{b.e.w0},
                    B.xyz + 3 * std::size_t{b.e.w1}))
    return;  // rule 2
  const TopoEdge& eb = b.e;
  emit(out, job, CPrim{{eb.v0, eb.v1, eb.v1}, {s.v0, s.v0, s.v1}, 0}, B.xyz, A.xyz);
  emit(out, job, CPrim{{eb.v0, eb.v1, eb.v0}, {s.v0, s.v1, s.v1}, 0}, B.xyz, A.xyz);
}

// edge(B) ⊕ edge(−A), every pair: kPerBlock edges of A per block, B's edges over the threads.
__global__ void edgeEdgeKernel(const Segment* segs, int nSegs, const DevTopo* topo, const DevBuildJob* jobs,
                               Output out) {
  __shared__ alignas(EdgeSlot) unsigned char storage[kPerBlock * sizeof(EdgeSlot)];
  EdgeSlot* edges = reinterpret_cast<EdgeSlot*>(storage);
  const Segment sg = blockSegment(segs, nSegs);
  const DevBuildJob& J = jobs[sg.job];
  const DevTopo& A = topo[J.ga];
  const DevTopo& B = topo[J.gb];
  const std::uint32_t e0 = (blockIdx.x - sg.firstBlock) * kPerBlock;
  if (threadIdx.x < kPerBlock) edges[threadIdx.x] = edgeSlotOf(J, A, B, e0 + threadIdx.x);
  __syncthreads();
  for (std::uint32_t ib = threadIdx.x; ib < B.edgeCount; ib += blockDim.x) {
    const BEdge b = bEdgeOf(J, B, ib);
    if (b.skip) continue;
    for (int k = 0; k < kPerBlock; ++k) testEdgePair(out, sg.job, J, A, B, edges[k], b);
  }
}

// Does B's edge ib list `list` among its cells (ascending)?
__device__ bool inList(const DevBuckets& b, std::uint32_t ib, int list) {
  for (std::uint32_t k = b.cellStart[ib]; k < b.cellStart[ib + 1]; ++k) {
    const int c = static_cast<int>(b.cells[k]);
    if (c >= list) return c == list;
  }
  return false;
}

// edge(B) ⊕ edge(−A) through the Gauss-map lists, CSpaceObject::build's candidates: one warp per
// A edge (kPerBlock per block) walks B's lists of the cells its arc covers (−A's: the antipodes
// of A's cells; surfaces: the cells themselves) and B's edges too wide to bucket. A B edge in
// several of those lists is tested from the first only. An arc wider than the buckets (or no
// culling) takes every B edge, as on the host.
__global__ void edgeEdgeBucketKernel(const Segment* segs, int nSegs, const DevTopo* topo, const DevBuildJob* jobs,
                                     Output out) {
  const Segment sg = blockSegment(segs, nSegs);
  const DevBuildJob& J = jobs[sg.job];
  const DevTopo& A = topo[J.ga];
  const DevTopo& B = topo[J.gb];
  const std::uint32_t lane = threadIdx.x % 32;
  const std::uint32_t ia = (blockIdx.x - sg.firstBlock) * kPerBlock + threadIdx.x / 32;
  const EdgeSlot s = edgeSlotOf(J, A, B, ia);
  if (!s.active) return;
  const DevBuckets& mine = J.doCull ? A.edgeBuckets : A.surfaceEdgeBuckets;
  const DevBuckets& theirs = J.doCull ? B.edgeBuckets : B.surfaceEdgeBuckets;
  if (!J.cull || s.cap.anywhere() || !mine.valid || !theirs.valid) {
    for (std::uint32_t ib = lane; ib < B.edgeCount; ib += 32) testEdgePair(out, sg.job, J, A, B, s, bEdgeOf(J, B, ib));
    return;
  }
  const std::uint32_t cb = mine.cellStart[ia], ce = mine.cellStart[ia + 1];
  auto listOf = [&](std::uint32_t k) {
    const int c = static_cast<int>(mine.cells[k]);
    return J.doCull ? cspace::GaussBuckets::antipode(c) : c;
  };
  for (std::uint32_t k = cb; k < ce; ++k) {
    const int list = listOf(k);
    for (std::uint32_t i = theirs.start[list] + lane; i < theirs.start[list + 1]; i += 32) {
      const std::uint32_t ib = theirs.items[i];
      bool earlier = false;
      for (std::uint32_t k2 = cb; k2 < k && !earlier; ++k2) earlier = inList(theirs, ib, listOf(k2));
      if (!earlier) testEdgePair(out, sg.job, J, A, B, s, bEdgeOf(J, B, ib));
    }
  }
  for (std::uint32_t i = lane; i < theirs.alwaysCount; i += 32)
    testEdgePair(out, sg.job, J, A, B, s, bEdgeOf(J, B, theirs.always[i]));
}

}  // namespace

void launchRegionSums(const DevBuildJob* jobs, const int* regionJobs, unsigned count) {
  prefixSumKernel<<<count, 256>>>(jobs, regionJobs);
  DISMANTLE_CUDA_CHECK_LAUNCH("prefixSumKernel");
}

void launchFaceVertex(const Segment* segs, int count, unsigned blocks, const DevTopo* topo, const DevBuildJob* jobs,
                      const Output& out) {
  faceVertexKernel<<<blocks, kBuildThreads>>>(segs, count, topo, jobs, out);
  DISMANTLE_CUDA_CHECK_LAUNCH("faceVertexKernel");
}

void launchEdgeEdge(const Segment* segs, int count, unsigned blocks, const DevTopo* topo, const DevBuildJob* jobs,
                    const Output& out, bool bucketed) {
  if (bucketed) {
    edgeEdgeBucketKernel<<<blocks, 32 * kPerBlock>>>(segs, count, topo, jobs, out);
    DISMANTLE_CUDA_CHECK_LAUNCH("edgeEdgeBucketKernel");
    return;
  }
  edgeEdgeKernel<<<blocks, kBuildThreads>>>(segs, count, topo, jobs, out);
  DISMANTLE_CUDA_CHECK_LAUNCH("edgeEdgeKernel");
}

}  // namespace dismantle::gpu
