// The device's C-space build (cuda_cspace_build.h): the topologies uploaded once, then per batch
// the jobs, their regions and block segments, the culling kernels (cuda_cull_kernels.h) and the
// hierarchies (cuda_obstacle_trees.h).
#include "gpu/cuda_cspace_build.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "engine/core/error.h"
#include "engine/preprocess/cspace/query_region.h"
#include "gpu/cuda_check.h"
#include "gpu/cuda_cull_kernels.h"
#include "gpu/cuda_obstacle_trees.h"
#include "gpu/device_buffer.h"

namespace dismantle::gpu {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

template <class T>
void append(std::vector<T>& all, const std::vector<T>& part, std::size_t& offset) {
  offset = all.size();
  all.insert(all.end(), part.begin(), part.end());
}

// A GaussBuckets' five arrays appended to one buffer; their offsets, or none when it was never
// built (a surface's solid buckets).
struct BucketOffsets {
  std::size_t start = 0, items = 0, always = 0, cellStart = 0, cells = 0, alwaysCount = 0;
  bool valid = false;
};
BucketOffsets appendBuckets(std::vector<std::uint32_t>& all, const cspace::GaussBuckets& b, std::size_t items) {
  BucketOffsets o;
  o.valid = b.listStart().size() == cspace::GaussBuckets::kCells + 1 && b.itemCellStart().size() == items + 1;
  if (!o.valid) return o;
  append(all, b.listStart(), o.start);
  append(all, b.listItems(), o.items);
  append(all, b.alwaysItems(), o.always);
  append(all, b.itemCellStart(), o.cellStart);
  append(all, b.itemCells(), o.cells);
  o.alwaysCount = b.alwaysItems().size();
  return o;
}
DevBuckets devBuckets(const std::uint32_t* base, const BucketOffsets& o) {
  DevBuckets d;
  if (!o.valid) return d;
  d.start = base + o.start;
  d.items = base + o.items;
  d.always = base + o.always;
  d.cellStart = base + o.cellStart;
  d.cells = base + o.cells;
  d.alwaysCount = static_cast<std::uint32_t>(o.alwaysCount);
  d.valid = 1;
  return d;
}

}  // namespace

struct DeviceObstacleBuilder::Impl {
  std::vector<DevTopo> hostTopo;  // device pointers
  DeviceBuffer<double> xyz, faceNormal;
  DeviceBuffer<Tri> tris;
  DeviceBuffer<std::uint32_t> nbrStart, nbr;
  DeviceBuffer<CapReach> vertexReach, surfaceVertexReach, edgeReach, surfaceEdgeReach;
  DeviceBuffer<TopoEdge> edges;
  DeviceBuffer<std::uint32_t> buckets;  // every group's edge buckets (appendBuckets)
  DeviceBuffer<DevTopo> topo;
  bool bucketedEdges = false;
  // Per batch.
  DeviceBuffer<DevBuildJob> jobs;
  DeviceBuffer<Segment> fvSegs, eeSegs;
  DeviceBuffer<std::uint64_t> regionBits;
  DeviceBuffer<std::uint32_t> regionSums;
  DeviceBuffer<int> regionJobs;
  DeviceBuffer<CPrim> raw;  // kept primitives as culling appends them
  DeviceBuffer<std::uint32_t> jobOf, jobCount;
  DeviceBuffer<unsigned long long> counter;
  DeviceTrees trees;
};

DeviceObstacleBuilder::DeviceObstacleBuilder() : impl_(std::make_unique<Impl>()) {}
DeviceObstacleBuilder::~DeviceObstacleBuilder() = default;

void DeviceObstacleBuilder::setBucketedEdges(bool on) { impl_->bucketedEdges = on; }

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
  std::vector<std::uint32_t> buckets;
  std::vector<BucketOffsets> solidOff(topology.size()), surfaceOff(topology.size());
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
    solidOff[g] = appendBuckets(buckets, t.edgeBuckets, t.edges.size());
    surfaceOff[g] = appendBuckets(buckets, t.surfaceEdgeBuckets, t.edges.size());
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
  up(m.buckets, buckets);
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
    d.edgeBuckets = devBuckets(m.buckets.data(), solidOff[g]);
    d.surfaceEdgeBuckets = devBuckets(m.buckets.data(), surfaceOff[g]);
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
      sumsTotal += job.region->sumCount();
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
    launchRegionSums(m.jobs.data(), m.regionJobs.data(), static_cast<unsigned>(regionJobs.size()));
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
      launchFaceVertex(m.fvSegs.data(), static_cast<int>(fv.size()), fvBlocks, m.topo.data(), m.jobs.data(), out);
      DISMANTLE_CUDA_CHECK(cudaDeviceSynchronize());
    }
    timing_.faceVertexSeconds += secondsSince(t0);
    t0 = Clock::now();
    if (eeBlocks) {
      launchEdgeEdge(m.eeSegs.data(), static_cast<int>(ee.size()), eeBlocks, m.topo.data(), m.jobs.data(), out,
                     m.bucketedEdges);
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
  const PrimSource src{m.raw.data(), m.jobOf.data(), m.jobs.data(), m.topo.data()};
  const std::vector<TreeJob> ht = m.trees.build(src, perJob, hj, m.topo.data());
  timing_.treeSeconds += secondsSince(tTrees);
  std::vector<cspace::ObstacleView> views(nj);
  std::uint64_t primTotal = 0;
  for (std::size_t j = 0; j < nj; ++j) {
    jobs[j].primitives = ht[j].prims;
    primTotal += ht[j].prims;
  }
  if (primTotal != n) throw Error("internal error: the device's primitive counts disagree");
  for (std::size_t j = 0; j < nj; ++j) {
    cspace::ObstacleView& v = views[j];
    const TreeJob& t = ht[j];
    v.nodes = t.prims ? m.trees.nodes() + t.nodeBase : nullptr;
    v.prims = t.prims ? m.trees.prims() + t.primBase : nullptr;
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
  const std::size_t held = m.raw.size() * (sizeof(CPrim) + 4) + m.trees.heldBytes();
  const double usable = 0.7 * static_cast<double>(freeBytes + held);
  return static_cast<std::uint64_t>(usable / kBytesPerPrimitive);
}

}  // namespace dismantle::gpu
