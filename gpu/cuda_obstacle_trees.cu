// The hierarchies of the device's C-space build (cuda_obstacle_trees.h).
#include "gpu/cuda_obstacle_trees.h"

#include <cub/device/device_radix_sort.cuh>

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "engine/geometry/morton.h"
#include "gpu/cuda_check.h"

namespace dismantle::gpu {
namespace {

// Doubles as unsigned integers in the same order, for atomicMin/atomicMax.
__device__ unsigned long long orderedBits(double x) {
  const unsigned long long u = static_cast<unsigned long long>(__double_as_longlong(x));
  return (u >> 63) ? ~u : (u | (1ull << 63));
}
__device__ double fromOrderedBits(unsigned long long u) {
  return __longlong_as_double(static_cast<long long>((u >> 63) ? (u & ~(1ull << 63)) : ~u));
}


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

// Sort keys: the obstacle in the top kJobBits bits, then the top bits of the 63-bit Morton code.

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

unsigned blocksFor(std::size_t n) { return static_cast<unsigned>((n + kBuildThreads - 1) / kBuildThreads); }

}  // namespace

std::vector<TreeJob> DeviceTrees::build(const PrimSource& src, const std::vector<std::uint32_t>& kept,
                                        const std::vector<DevBuildJob>& jobs, const DevTopo* topo) {
  const std::size_t nj = kept.size();
  std::vector<TreeJob> ht(nj);
  std::uint64_t nodeTotal = 0, n = 0;
  int maxDepth = 0;
  for (std::size_t j = 0; j < nj; ++j) {
    TreeJob& t = ht[j];
    t.ga = jobs[j].ga;
    t.gb = jobs[j].gb;
    t.primBase = n;
    t.prims = kept[j];
    n += t.prims;
    while ((std::uint64_t{4} << t.depth) < t.prims) ++t.depth;  // leaves of 2–4 (or one of up to 4)
    t.nodeBase = nodeTotal;
    t.nodes = t.prims ? (std::uint64_t{2} << t.depth) - 1 : 0;
    nodeTotal += t.nodes;
    maxDepth = std::max(maxDepth, t.depth);
  }
  if (n == 0) return ht;
  sorted_.allocate(n);
  order_.allocate(n);
  orderOut_.allocate(n);
  keys_.allocate(n);
  keysOut_.allocate(n);
  std::vector<unsigned long long> initBounds(6 * nj);
  for (std::size_t j = 0; j < nj; ++j)
    for (int c = 0; c < 3; ++c) initBounds[6 * j + c] = ~0ull, initBounds[6 * j + 3 + c] = 0;
  bounds_.upload(initBounds);
  centreBoundsKernel<<<blocksFor(n), kBuildThreads>>>(src, n, bounds_.data());
  DISMANTLE_CUDA_CHECK_LAUNCH("centreBoundsKernel");
  mortonKeyKernel<<<blocksFor(n), kBuildThreads>>>(src, n, bounds_.data(), keys_.data(), order_.data());
  DISMANTLE_CUDA_CHECK_LAUNCH("mortonKeyKernel");
  std::size_t tempBytes = 0;
  DISMANTLE_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(nullptr, tempBytes, keys_.data(), keysOut_.data(),
                                                       order_.data(), orderOut_.data(), n));
  sortTemp_.allocate(std::max<std::size_t>(tempBytes, 1));
  DISMANTLE_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(sortTemp_.data(), tempBytes, keys_.data(), keysOut_.data(),
                                                       order_.data(), orderOut_.data(), n));
  gatherKernel<<<blocksFor(n), kBuildThreads>>>(src.prims, orderOut_.data(), n, sorted_.data());
  DISMANTLE_CUDA_CHECK_LAUNCH("gatherKernel");
  trees_.upload(ht);
  nodes_.allocate(nodeTotal);
  for (int h = 0; h <= maxDepth; ++h) {
    nodeKernel<<<blocksFor(nodeTotal), kBuildThreads>>>(trees_.data(), static_cast<int>(nj), nodeTotal,
                                                        sorted_.data(), topo, nodes_.data(), h);
    DISMANTLE_CUDA_CHECK_LAUNCH("nodeKernel");
  }
  DISMANTLE_CUDA_CHECK(cudaDeviceSynchronize());
  return ht;
}

std::size_t DeviceTrees::heldBytes() const {
  return sorted_.size() * sizeof(CPrim) + keys_.size() * 16 + order_.size() * 8 + nodes_.size() * sizeof(BvhNode);
}

}  // namespace dismantle::gpu
