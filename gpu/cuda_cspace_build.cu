// The device's C-space build (cuda_cspace_build.h): candidates and culling in two kernels (face–
// vertex both ways, edge–edge), kept primitives appended to one array, then per obstacle a
// Morton-ordered BVH: boxes and per-obstacle centroid bounds, one radix sort of (obstacle, code)
// keys, leaves and inner nodes level by level.
#include "gpu/cuda_cspace_build.h"

#include <cub/device/device_radix_sort.cuh>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "engine/core/error.h"
#include "engine/geometry/morton.h"
#include "engine/preprocess/cspace/candidate_rules_impl.h"
#include "engine/preprocess/cspace/culling_impl.h"
#include "engine/preprocess/cspace/query_region.h"
#include "gpu/cuda_check.h"
#include "gpu/device_buffer.h"

namespace dismantle::gpu {
namespace {

using cspace::BvhNode;
using cspace::CapReach;
using cspace::CPrim;
using cspace::FaceData;
using cspace::RegionGrid;
using cspace::TopoEdge;

// One group's representative in device memory.
struct DevTopo {
  const double* xyz = nullptr;
  const Tri* tris = nullptr;
  const double* faceNormal = nullptr;  // unit, 3 per triangle
  const std::uint32_t* nbrStart = nullptr;
  const std::uint32_t* nbr = nullptr;
  const CapReach* vertexReach = nullptr;         // cullable meshes only
  const CapReach* surfaceVertexReach = nullptr;  // every mesh
  const TopoEdge* edges = nullptr;
  const CapReach* edgeReach = nullptr;  // cullable meshes only
  const CapReach* surfaceEdgeReach = nullptr;
  std::uint32_t vertices = 0, triangles = 0, edgeCount = 0;
  int orientation = 1;
  int cullable = 0;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};  // box of the vertices
  double absMax = 0;                            // max |coordinate|
};

// One obstacle of the batch: its groups, rules and region.
struct DevBuildJob {
  int ga = 0, gb = 0;
  int cull = 1, doCull = 0, surfaceCull = 0;
  int hasRegion = 0;
  RegionGrid region;  // device pointers when hasRegion
};

// A run of blocks over one job's faces of X (against Y's vertices) or A's edges (against B's).
struct Segment {
  int job = 0;
  int xIsB = 0;                // face–vertex: X = B (face(B) + vertex(−A)); else X = A
  std::uint32_t firstBlock = 0;
};

struct Output {
  CPrim* prims;
  std::uint32_t* jobOf;
  unsigned long long* count;  // appended so far (may exceed capacity: the batch is rerun)
  std::uint32_t* jobCount;
  unsigned long long capacity;
};

constexpr int kThreads = 128;
constexpr int kPerBlock = 8;  // faces or A edges per block, held in shared memory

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

// edge(B) ⊕ edge(−A), the host's edge scan: kPerBlock edges of A per block, B's edges over the
// threads; each pair kept gives the parallelogram's two triangles.
__global__ void edgeEdgeKernel(const Segment* segs, int nSegs, const DevTopo* topo, const DevBuildJob* jobs,
                               Output out) {
  __shared__ alignas(EdgeSlot) unsigned char storage[kPerBlock * sizeof(EdgeSlot)];
  EdgeSlot* edges = reinterpret_cast<EdgeSlot*>(storage);
  const Segment sg = blockSegment(segs, nSegs);
  const DevBuildJob& J = jobs[sg.job];
  const DevTopo& A = topo[J.ga];
  const DevTopo& B = topo[J.gb];
  const std::uint32_t e0 = (blockIdx.x - sg.firstBlock) * kPerBlock;
  if (threadIdx.x < kPerBlock) {
    EdgeSlot& s = edges[threadIdx.x];
    const std::uint32_t ia = e0 + threadIdx.x;
    s.active = ia < A.edgeCount;
    if (s.active) {
      const TopoEdge ea = A.edges[ia];
      s.v0 = ea.v0, s.v1 = ea.v1, s.w0 = ea.w0, s.w1 = ea.w1;
      const double* p0 = A.xyz + 3 * std::size_t{ea.v0};
      const double* p1 = A.xyz + 3 * std::size_t{ea.v1};
      for (int c = 0; c < 3; ++c) s.lo[c] = fmin(p0[c], p1[c]), s.hi[c] = fmax(p0[c], p1[c]);
      s.active = !(J.doCull && ea.reflex) && reachable(J, B.lo, B.hi, s.lo, s.hi);  // rule 3, region
      if (J.cull) s.cap = J.doCull ? A.edgeReach[ia] : A.surfaceEdgeReach[ia];
    }
  }
  __syncthreads();
  for (std::uint32_t ib = threadIdx.x; ib < B.edgeCount; ib += blockDim.x) {
    const TopoEdge eb = B.edges[ib];
    if (J.doCull && eb.reflex) continue;  // rule 3
    const CapReach capB = J.cull ? (J.doCull ? B.edgeReach[ib] : B.surfaceEdgeReach[ib]) : CapReach{};
    const double* b0 = B.xyz + 3 * std::size_t{eb.v0};
    const double* b1 = B.xyz + 3 * std::size_t{eb.v1};
    double bLo[3], bHi[3];
    for (int c = 0; c < 3; ++c) bLo[c] = fmin(b0[c], b1[c]), bHi[c] = fmax(b0[c], b1[c]);
    for (int k = 0; k < kPerBlock; ++k) {
      const EdgeSlot& s = edges[k];
      if (!s.active) continue;
      if (J.cull && cspace::capsApart(s.cap, capB)) continue;  // arcs (wedges) cannot meet
      if (!reachable(J, bLo, bHi, s.lo, s.hi)) continue;
      if (J.cull && !cspace::edgeEdgeMayContributeFast<false>(
                        A.xyz + 3 * std::size_t{s.v0}, A.xyz + 3 * std::size_t{s.v1}, A.xyz + 3 * std::size_t{s.w0},
                        A.xyz + 3 * std::size_t{s.w1}, b0, b1, B.xyz + 3 * std::size_t{eb.w0},
                        B.xyz + 3 * std::size_t{eb.w1}))
        continue;  // rule 2
      emit(out, sg.job, CPrim{{eb.v0, eb.v1, eb.v1}, {s.v0, s.v0, s.v1}, 0}, B.xyz, A.xyz);
      emit(out, sg.job, CPrim{{eb.v0, eb.v1, eb.v0}, {s.v0, s.v1, s.v1}, 0}, B.xyz, A.xyz);
    }
  }
}

// Doubles as unsigned integers in the same order, for atomicMin/atomicMax.
__device__ unsigned long long orderedBits(double x) {
  const unsigned long long u = static_cast<unsigned long long>(__double_as_longlong(x));
  return (u >> 63) ? ~u : (u | (1ull << 63));
}
__device__ double fromOrderedBits(unsigned long long u) {
  return __longlong_as_double(static_cast<long long>((u >> 63) ? (u & ~(1ull << 63)) : ~u));
}

struct PrimSource {
  const CPrim* prims;
  const std::uint32_t* jobOf;
  const DevBuildJob* jobs;
  const DevTopo* topo;
};

// The primitive's box, as CSpaceObject::buildBvh computes it (b − a per vertex, rounded).
__device__ void primBox(const PrimSource& src, std::size_t k, double* lo, double* hi) {
  const CPrim q = src.prims[k];
  const DevBuildJob& J = src.jobs[src.jobOf[k]];
  const double* xa = src.topo[J.ga].xyz;
  const double* xb = src.topo[J.gb].xyz;
  for (int c = 0; c < 3; ++c) {
    double l = INFINITY, h = -INFINITY;
    for (int i = 0; i < 3; ++i) {
      const double v = xb[3 * std::size_t{q.b[i]} + c] - xa[3 * std::size_t{q.a[i]} + c];
      l = fmin(l, v);
      h = fmax(h, v);
    }
    lo[c] = l;
    hi[c] = h;
  }
}

// Per obstacle, the bounds of twice the box centres (lo[3], hi[3] as ordered bits).
__global__ void centreBoundsKernel(PrimSource src, std::size_t n, unsigned long long* bounds) {
  const std::size_t k = blockIdx.x * std::size_t{blockDim.x} + threadIdx.x;
  if (k >= n) return;
  double lo[3], hi[3];
  primBox(src, k, lo, hi);
  unsigned long long* b = bounds + 6 * std::size_t{src.jobOf[k]};
  for (int c = 0; c < 3; ++c) {
    const unsigned long long u = orderedBits(lo[c] + hi[c]);
    atomicMin(b + c, u);
    atomicMax(b + 3 + c, u);
  }
}

// Sort keys: the obstacle in the top 20 bits, then the top 44 bits of the 63-bit Morton code.
constexpr int kJobBits = 20;

__global__ void mortonKeyKernel(PrimSource src, std::size_t n, const unsigned long long* bounds,
                                unsigned long long* keys, std::uint32_t* order) {
  const std::size_t k = blockIdx.x * std::size_t{blockDim.x} + threadIdx.x;
  if (k >= n) return;
  double lo[3], hi[3], t[3];
  primBox(src, k, lo, hi);
  const std::uint32_t job = src.jobOf[k];
  const unsigned long long* b = bounds + 6 * std::size_t{job};
  for (int c = 0; c < 3; ++c) {
    const double clo = fromOrderedBits(b[c]), chi = fromOrderedBits(b[3 + c]);
    const double span = chi - clo;
    t[c] = span > 0 ? (lo[c] + hi[c] - clo) / span : 0.0;
  }
  keys[k] = (static_cast<unsigned long long>(job) << (64 - kJobBits)) | (mortonCode(t) >> (63 - (64 - kJobBits)));
  order[k] = static_cast<std::uint32_t>(k);
}

__global__ void gatherKernel(const CPrim* prims, const std::uint32_t* order, std::size_t n, CPrim* sorted) {
  const std::size_t k = blockIdx.x * std::size_t{blockDim.x} + threadIdx.x;
  if (k < n) sorted[k] = prims[order[k]];
}

// Per obstacle of the batch: where its primitives and nodes start, how many, its tree's depth.
struct TreeJob {
  std::uint64_t primBase = 0, prims = 0, nodeBase = 0, nodes = 0;
  int depth = 0;  // leaves at this level; node k of level L covers [i·n >> L, (i+1)·n >> L), i = k − (2^L − 1)
  int ga = 0, gb = 0;
};

__device__ int levelOf(std::uint64_t k) { return 63 - __clzll(static_cast<long long>(k + 1)); }

// The nodes of height h (leaves: 0) of every tree: leaves from their primitives' boxes, inner
// nodes from their children (children of local node k are 2k + 1 and 2k + 2).
__global__ void nodeKernel(const TreeJob* trees, int nTrees, std::uint64_t nNodes, const CPrim* prims,
                           const DevTopo* topo, BvhNode* nodes, int h) {
  const std::uint64_t g = blockIdx.x * std::uint64_t{blockDim.x} + threadIdx.x;
  if (g >= nNodes) return;
  int lo = 0, hi = nTrees - 1;  // the last tree whose nodeBase <= g
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (trees[mid].nodeBase <= g) lo = mid;
    else hi = mid - 1;
  }
  const TreeJob& t = trees[lo];
  const std::uint64_t k = g - t.nodeBase;
  const int level = levelOf(k);
  if (t.depth - level != h) return;
  BvhNode nd;
  for (int c = 0; c < 3; ++c) nd.lo[c] = INFINITY, nd.hi[c] = -INFINITY;
  if (level == t.depth) {
    const std::uint64_t i = k - ((std::uint64_t{1} << level) - 1);
    const std::uint64_t first = (i * t.prims) >> level, end = ((i + 1) * t.prims) >> level;
    nd.first = static_cast<std::int32_t>(first);
    nd.count = static_cast<std::int32_t>(end - first);
    const double* xa = topo[t.ga].xyz;
    const double* xb = topo[t.gb].xyz;
    for (std::uint64_t p = first; p < end; ++p) {
      const CPrim q = prims[t.primBase + p];
      for (int c = 0; c < 3; ++c)
        for (int v = 0; v < 3; ++v) {
          const double x = xb[3 * std::size_t{q.b[v]} + c] - xa[3 * std::size_t{q.a[v]} + c];
          nd.lo[c] = fmin(nd.lo[c], x);
          nd.hi[c] = fmax(nd.hi[c], x);
        }
    }
  } else {
    nd.left = static_cast<std::int32_t>(2 * k + 1);
    nd.right = static_cast<std::int32_t>(2 * k + 2);
    for (int side = 0; side < 2; ++side) {
      const BvhNode& c = nodes[t.nodeBase + 2 * k + 1 + static_cast<std::uint64_t>(side)];
      for (int a = 0; a < 3; ++a) nd.lo[a] = fmin(nd.lo[a], c.lo[a]), nd.hi[a] = fmax(nd.hi[a], c.hi[a]);
    }
  }
  nodes[g] = nd;
}

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

unsigned blocksFor(std::size_t n) { return static_cast<unsigned>((n + kThreads - 1) / kThreads); }

template <class T>
void append(std::vector<T>& all, const std::vector<T>& part, std::size_t& offset) {
  offset = all.size();
  all.insert(all.end(), part.begin(), part.end());
}

}  // namespace

struct DeviceObstacleBuilder::Impl {
  std::vector<DevTopo> hostTopo;  // device pointers
  DeviceBuffer<double> xyz, faceNormal;
  DeviceBuffer<Tri> tris;
  DeviceBuffer<std::uint32_t> nbrStart, nbr;
  DeviceBuffer<CapReach> vertexReach, surfaceVertexReach, edgeReach, surfaceEdgeReach;
  DeviceBuffer<TopoEdge> edges;
  DeviceBuffer<DevTopo> topo;
  // Per batch.
  DeviceBuffer<DevBuildJob> jobs;
  DeviceBuffer<Segment> fvSegs, eeSegs;
  DeviceBuffer<std::uint64_t> regionBits;
  DeviceBuffer<std::uint32_t> regionSums;
  DeviceBuffer<int> regionJobs;
  DeviceBuffer<CPrim> raw, sorted;
  DeviceBuffer<std::uint32_t> jobOf, jobCount, order, orderOut;
  DeviceBuffer<unsigned long long> counter, bounds, keys, keysOut;
  DeviceBuffer<unsigned char> sortTemp;
  DeviceBuffer<TreeJob> trees;
  DeviceBuffer<BvhNode> nodes;
};

DeviceObstacleBuilder::DeviceObstacleBuilder() : impl_(std::make_unique<Impl>()) {}
DeviceObstacleBuilder::~DeviceObstacleBuilder() = default;

void DeviceObstacleBuilder::prepare(const std::vector<cspace::MeshTopology>& topology) {
  Impl& m = *impl_;
  std::vector<double> xyz, normals;
  std::vector<Tri> tris;
  std::vector<std::uint32_t> nbrStart, nbr;
  std::vector<CapReach> vr, svr, er, ser;
  std::vector<TopoEdge> edges;
  struct Offsets {
    std::size_t xyz, normals, tris, nbrStart, nbr, vr, svr, er, ser, edges;
  };
  std::vector<Offsets> off(topology.size());
  for (std::size_t g = 0; g < topology.size(); ++g) {
    const cspace::MeshTopology& t = topology[g];
    append(xyz, t.xyz, off[g].xyz);
    append(normals, t.faceNormal, off[g].normals);
    append(tris, t.triangles, off[g].tris);
    append(nbrStart, t.nbrStart, off[g].nbrStart);
    append(nbr, t.nbr, off[g].nbr);
    append(vr, t.vertexReach, off[g].vr);
    append(svr, t.surfaceVertexReach, off[g].svr);
    append(er, t.edgeReach, off[g].er);
    append(ser, t.surfaceEdgeReach, off[g].ser);
    append(edges, t.edges, off[g].edges);
  }
  // Every buffer holds at least one element, so every pointer below is a valid device address.
  auto up = [](auto& buf, auto& host) {
    if (host.empty()) host.resize(1);
    buf.upload(host);
  };
  up(m.xyz, xyz);
  up(m.faceNormal, normals);
  up(m.tris, tris);
  up(m.nbrStart, nbrStart);
  up(m.nbr, nbr);
  up(m.vertexReach, vr);
  up(m.surfaceVertexReach, svr);
  up(m.edgeReach, er);
  up(m.surfaceEdgeReach, ser);
  up(m.edges, edges);
  m.hostTopo.assign(topology.size(), DevTopo{});
  for (std::size_t g = 0; g < topology.size(); ++g) {
    const cspace::MeshTopology& t = topology[g];
    DevTopo& d = m.hostTopo[g];
    d.xyz = m.xyz.data() + off[g].xyz;
    d.faceNormal = m.faceNormal.data() + off[g].normals;
    d.tris = m.tris.data() + off[g].tris;
    d.nbrStart = m.nbrStart.data() + off[g].nbrStart;
    d.nbr = m.nbr.data() + off[g].nbr;
    d.vertexReach = m.vertexReach.data() + off[g].vr;
    d.surfaceVertexReach = m.surfaceVertexReach.data() + off[g].svr;
    d.edgeReach = m.edgeReach.data() + off[g].er;
    d.surfaceEdgeReach = m.surfaceEdgeReach.data() + off[g].ser;
    d.edges = m.edges.data() + off[g].edges;
    d.vertices = static_cast<std::uint32_t>(t.vertexCount());
    d.triangles = static_cast<std::uint32_t>(t.triangles.size());
    d.edgeCount = static_cast<std::uint32_t>(t.edges.size());
    d.orientation = t.orientation;
    d.cullable = t.cullable ? 1 : 0;
    t.bounds(d.lo, d.hi);
    for (double x : t.xyz) d.absMax = std::max(d.absMax, std::abs(x));
    if (t.cullable && (t.vertexReach.size() != t.vertexCount() || t.edgeReach.size() != t.edges.size()))
      throw Error("internal error: a cullable topology without its vertex and edge caps");
    if (t.vertexCount() > 0 &&
        (t.surfaceVertexReach.size() != t.vertexCount() || t.surfaceEdgeReach.size() != t.edges.size() ||
         t.faceNormal.size() != 3 * t.triangles.size() || t.nbrStart.size() != t.vertexCount() + 1))
      throw Error("internal error: a topology without its surface caps, normals or vertex stars");
  }
  std::vector<DevTopo> topoCopy = m.hostTopo;
  up(m.topo, topoCopy);
}

const double* DeviceObstacleBuilder::vertices(int g) const { return impl_->hostTopo[static_cast<std::size_t>(g)].xyz; }
double DeviceObstacleBuilder::scale(int g) const { return impl_->hostTopo[static_cast<std::size_t>(g)].absMax; }

std::optional<std::vector<cspace::ObstacleView>> DeviceObstacleBuilder::build(cspace::CastJob* jobs, std::size_t nj,
                                                                              std::uint64_t maxPrimitives,
                                                                              std::vector<std::uint32_t>& kept) {
  Impl& m = *impl_;
  if (nj == 0) return std::vector<cspace::ObstacleView>{};
  if (nj >= (std::size_t{1} << kJobBits)) throw Error("internal error: too many obstacles in one device batch");
  // The jobs, their regions (bits and prefix sums concatenated) and the block segments.
  std::vector<DevBuildJob> hj(nj);
  // Only the reached-cell bits travel (a 64³ region: 32 KB); its prefix sums (1.1 MB) are
  // recomputed on the device (prefixSumKernel): uploading them cost 2CylinderEngine 0.9 s.
  std::vector<std::uint64_t> bits;
  std::size_t sumsTotal = 0;
  std::vector<int> regionJobs;
  std::vector<std::size_t> bitsOff(nj, 0), sumsOff(nj, 0);
  std::vector<Segment> fv, ee;
  std::uint32_t fvBlocks = 0, eeBlocks = 0;
  for (std::size_t j = 0; j < nj; ++j) {
    const cspace::CastJob& job = jobs[j];
    const DevTopo& A = m.hostTopo[static_cast<std::size_t>(job.groupA)];
    const DevTopo& B = m.hostTopo[static_cast<std::size_t>(job.groupB)];
    DevBuildJob& d = hj[j];
    d.ga = job.groupA;
    d.gb = job.groupB;
    d.cull = job.cull ? 1 : 0;
    d.doCull = job.cull && A.cullable && B.cullable;
    d.surfaceCull = job.cull && !d.doCull;
    if (job.region) {
      d.hasRegion = 1;
      d.region = job.region->grid();
      bitsOff[j] = bits.size();
      sumsOff[j] = sumsTotal;
      bits.insert(bits.end(), job.region->bits().begin(), job.region->bits().end());
      sumsTotal += job.region->sums().size();
      regionJobs.push_back(static_cast<int>(j));
    }
    auto addSeg = [](std::vector<Segment>& segs, std::uint32_t& blocks, int jj, int xIsB, std::uint32_t items) {
      if (items == 0) return;
      segs.push_back({jj, xIsB, blocks});
      blocks += (items + kPerBlock - 1) / kPerBlock;
    };
    if (A.vertices && B.vertices) {
      addSeg(fv, fvBlocks, static_cast<int>(j), 1, B.triangles);
      addSeg(fv, fvBlocks, static_cast<int>(j), 0, A.triangles);
      if (B.edgeCount) addSeg(ee, eeBlocks, static_cast<int>(j), 0, A.edgeCount);
    }
  }
  if (bits.empty()) bits.push_back(0);
  m.regionBits.upload(bits);
  m.regionSums.allocate(std::max<std::size_t>(sumsTotal, 1));
  for (std::size_t j = 0; j < nj; ++j)
    if (hj[j].hasRegion) {
      hj[j].region.bits = m.regionBits.data() + bitsOff[j];
      hj[j].region.sum = m.regionSums.data() + sumsOff[j];
    }
  m.jobs.upload(hj);
  if (!regionJobs.empty()) {
    m.regionJobs.upload(regionJobs);
    prefixSumKernel<<<static_cast<unsigned>(regionJobs.size()), 256>>>(m.jobs.data(), m.regionJobs.data());
    DISMANTLE_CUDA_CHECK_LAUNCH("prefixSumKernel");
  }
  if (!fv.empty()) m.fvSegs.upload(fv);
  if (!ee.empty()) m.eeSegs.upload(ee);

  // Candidates and culling; rerun once with room for every kept primitive if they did not fit.
  if (m.raw.size() == 0) {
    m.raw.allocate(std::size_t{1} << 22);
    m.jobOf.allocate(std::size_t{1} << 22);
  }
  m.counter.allocate(1);
  m.jobCount.allocate(nj);
  unsigned long long total = 0;
  for (int attempt = 0; attempt < 2; ++attempt) {
    m.counter.fillBytes(0);
    m.jobCount.fillBytes(0);
    const Output out{m.raw.data(), m.jobOf.data(), m.counter.data(), m.jobCount.data(), m.raw.size()};
    auto t0 = Clock::now();
    if (fvBlocks) {
      faceVertexKernel<<<fvBlocks, kThreads>>>(m.fvSegs.data(), static_cast<int>(fv.size()), m.topo.data(),
                                               m.jobs.data(), out);
      DISMANTLE_CUDA_CHECK_LAUNCH("faceVertexKernel");
      DISMANTLE_CUDA_CHECK(cudaDeviceSynchronize());
    }
    timing_.faceVertexSeconds += secondsSince(t0);
    t0 = Clock::now();
    if (eeBlocks) {
      edgeEdgeKernel<<<eeBlocks, kThreads>>>(m.eeSegs.data(), static_cast<int>(ee.size()), m.topo.data(),
                                             m.jobs.data(), out);
      DISMANTLE_CUDA_CHECK_LAUNCH("edgeEdgeKernel");
    }
    m.counter.download(&total, 1);  // synchronises
    timing_.edgeEdgeSeconds += secondsSince(t0);
    if (total <= m.raw.size()) break;
    if (total > maxPrimitives) break;  // more than the device holds: the caller splits the batch
    m.raw.allocate(total + total / 8);
    m.jobOf.allocate(total + total / 8);
  }
  std::vector<std::uint32_t>& perJob = kept;
  perJob.assign(nj, 0);
  m.jobCount.download(perJob.data(), nj);
  if (total > maxPrimitives) return std::nullopt;
  if (total > m.raw.size()) throw Error("internal error: the device's kept primitives changed between two runs");
  const std::size_t n = static_cast<std::size_t>(total);

  // Trees: each obstacle's primitives in Morton order of their box centres, one sort for the batch.
  const auto tTrees = Clock::now();
  std::vector<TreeJob> ht(nj);
  std::uint64_t nodeTotal = 0, primTotal = 0;
  int maxDepth = 0;
  for (std::size_t j = 0; j < nj; ++j) {
    TreeJob& t = ht[j];
    t.ga = hj[j].ga;
    t.gb = hj[j].gb;
    t.primBase = primTotal;
    t.prims = perJob[j];
    primTotal += t.prims;
    while ((std::uint64_t{4} << t.depth) < t.prims) ++t.depth;  // leaves of 2–4 (or one of up to 4)
    t.nodeBase = nodeTotal;
    t.nodes = t.prims ? (std::uint64_t{2} << t.depth) - 1 : 0;
    nodeTotal += t.nodes;
    maxDepth = std::max(maxDepth, t.depth);
    jobs[j].primitives = t.prims;
  }
  if (primTotal != n) throw Error("internal error: the device's primitive counts disagree");
  std::vector<cspace::ObstacleView> views(nj);
  if (n > 0) {
    m.sorted.allocate(n);
    m.order.allocate(n);
    m.orderOut.allocate(n);
    m.keys.allocate(n);
    m.keysOut.allocate(n);
    std::vector<unsigned long long> initBounds(6 * nj);
    for (std::size_t j = 0; j < nj; ++j)
      for (int c = 0; c < 3; ++c) initBounds[6 * j + c] = ~0ull, initBounds[6 * j + 3 + c] = 0;
    m.bounds.upload(initBounds);
    const PrimSource src{m.raw.data(), m.jobOf.data(), m.jobs.data(), m.topo.data()};
    centreBoundsKernel<<<blocksFor(n), kThreads>>>(src, n, m.bounds.data());
    DISMANTLE_CUDA_CHECK_LAUNCH("centreBoundsKernel");
    mortonKeyKernel<<<blocksFor(n), kThreads>>>(src, n, m.bounds.data(), m.keys.data(), m.order.data());
    DISMANTLE_CUDA_CHECK_LAUNCH("mortonKeyKernel");
    std::size_t tempBytes = 0;
    DISMANTLE_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(nullptr, tempBytes, m.keys.data(), m.keysOut.data(),
                                                         m.order.data(), m.orderOut.data(), n));
    m.sortTemp.allocate(std::max<std::size_t>(tempBytes, 1));
    DISMANTLE_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(m.sortTemp.data(), tempBytes, m.keys.data(),
                                                         m.keysOut.data(), m.order.data(), m.orderOut.data(), n));
    gatherKernel<<<blocksFor(n), kThreads>>>(m.raw.data(), m.orderOut.data(), n, m.sorted.data());
    DISMANTLE_CUDA_CHECK_LAUNCH("gatherKernel");
    m.trees.upload(ht);
    m.nodes.allocate(nodeTotal);
    for (int h = 0; h <= maxDepth; ++h) {
      nodeKernel<<<blocksFor(nodeTotal), kThreads>>>(m.trees.data(), static_cast<int>(nj), nodeTotal,
                                                     m.sorted.data(), m.topo.data(), m.nodes.data(), h);
      DISMANTLE_CUDA_CHECK_LAUNCH("nodeKernel");
    }
    DISMANTLE_CUDA_CHECK(cudaDeviceSynchronize());
  }
  timing_.treeSeconds += secondsSince(tTrees);
  for (std::size_t j = 0; j < nj; ++j) {
    cspace::ObstacleView& v = views[j];
    const TreeJob& t = ht[j];
    v.nodes = t.prims ? m.nodes.data() + t.nodeBase : nullptr;
    v.prims = t.prims ? m.sorted.data() + t.primBase : nullptr;
    v.xyzA = m.hostTopo[static_cast<std::size_t>(t.ga)].xyz;
    v.xyzB = m.hostTopo[static_cast<std::size_t>(t.gb)].xyz;
    v.scale = std::max(m.hostTopo[static_cast<std::size_t>(t.ga)].absMax, m.hostTopo[static_cast<std::size_t>(t.gb)].absMax);
  }
  return views;
}

std::uint64_t DeviceObstacleBuilder::primitiveCapacity() {
  std::size_t freeBytes = 0, totalBytes = 0;
  DISMANTLE_CUDA_CHECK(cudaMemGetInfo(&freeBytes, &totalBytes));
  // What is free now and what this builder holds already, less room for the queries and CUB.
  const Impl& m = *impl_;
  const std::size_t held = m.raw.size() * (sizeof(CPrim) + 4) + m.sorted.size() * sizeof(CPrim) +
                           m.keys.size() * 16 + m.order.size() * 8 + m.nodes.size() * sizeof(BvhNode);
  const double usable = 0.7 * static_cast<double>(freeBytes + held);
  return static_cast<std::uint64_t>(usable / kBytesPerPrimitive);
}

}  // namespace dismantle::gpu
