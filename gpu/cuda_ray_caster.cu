// Host side of the CUDA ray caster: flattens a batch of obstacles (BVHs built in parallel on the
// host), uploads them with the queries, runs one kernel per query kind and reads the answers.
#include "gpu/cuda_ray_caster.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "gpu/cspace_query.cuh"
#include "gpu/cuda_prefilter.h"
#include "gpu/cuda_check.h"
#include "gpu/device_buffer.h"
#include "gpu/device_query.h"

namespace dismantle::gpu {
namespace {

constexpr int kBlock = 128;

// Pass 1: every query, filtered (lean frames, full occupancy).
__global__ void anyHitFilteredKernel(const DevJob* jobs, const DevAnyHit* queries, std::size_t count,
                                     std::uint8_t* hit) {
  const std::size_t i = blockIdx.x * static_cast<std::size_t>(blockDim.x) + threadIdx.x;
  if (i >= count) return;
  const DevAnyHit q = queries[i];
  hit[i] = static_cast<std::uint8_t>(cspace::anyHitWalk<cspace::FilteredTests>(jobs[q.job], q.r, q.d));
}

__global__ void firstStopFilteredKernel(const DevJob* jobs, const DevFirstStop* queries, std::size_t count,
                                        double delta, int* first) {
  const std::size_t i = blockIdx.x * static_cast<std::size_t>(blockDim.x) + threadIdx.x;
  if (i >= count) return;
  const DevFirstStop q = queries[i];
  first[i] = cspace::firstBlockedStopWalk<cspace::FilteredTests>(jobs[q.job], q.o, q.p, delta, q.lastStop);
}

// Pass 2: only the queries pass 1 left undecided, exactly (the reference's tests).
__global__ void anyHitExactKernel(const DevJob* jobs, const DevAnyHit* queries, const std::uint32_t* which,
                                  std::size_t count, std::uint8_t* hit) {
  const std::size_t i = blockIdx.x * static_cast<std::size_t>(blockDim.x) + threadIdx.x;
  if (i >= count) return;
  const std::uint32_t k = which[i];
  const DevAnyHit q = queries[k];
  hit[k] = static_cast<std::uint8_t>(cspace::anyHitWalk<DevExactTests>(jobs[q.job], q.r, q.d));
}

__global__ void firstStopExactKernel(const DevJob* jobs, const DevFirstStop* queries, const std::uint32_t* which,
                                     std::size_t count, double delta, int* first) {
  const std::size_t i = blockIdx.x * static_cast<std::size_t>(blockDim.x) + threadIdx.x;
  if (i >= count) return;
  const std::uint32_t k = which[i];
  const DevFirstStop q = queries[k];
  first[k] = cspace::firstBlockedStopWalk<DevExactTests>(jobs[q.job], q.o, q.p, delta, q.lastStop);
}

unsigned gridFor(std::size_t count) { return static_cast<unsigned>((count + kBlock - 1) / kBlock); }

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

struct CudaRayCaster::Impl {
  int device = 0;
  const std::vector<cspace::MeshTopology>* topology = nullptr;  // from prepare(), outlives cast()
  DeviceBuffer<double> xyz;           // every group's representative, concatenated
  std::vector<std::size_t> xyzOffset; // per group, in doubles
  DeviceBuffer<cspace::BvhNode> nodes;
  DeviceBuffer<cspace::CPrim> prims;
  DeviceBuffer<DevJob> jobs;
  DeviceBuffer<DevAnyHit> anyHit;
  DeviceBuffer<std::uint8_t> hit;
  DeviceBuffer<DevFirstStop> firstStop;
  DeviceBuffer<int> first;
  DeviceBuffer<std::uint32_t> anyUndecided, firstUndecided;  // pass 2's query lists
  DeviceObstacleBuilder builder;  // obstacles built on the device (buildsObstacles())
};

CudaRayCaster::CudaRayCaster() : impl_(std::make_unique<Impl>()) {
  const CudaDeviceInfo& dev = cudaDevice();  // throws with the reason when unusable
  impl_->device = dev.device;
  DISMANTLE_CUDA_CHECK(cudaSetDevice(dev.device));
  // The casting thread waits for the kernels asleep instead of spinning: the host's cores build
  // the next chunk's C-space obstacles meanwhile (engine/preprocess/cspace/blocking.cpp). Only a scheduling hint:
  // older runtimes refuse it once the context exists (cudaErrorSetOnActiveProcess), and then the
  // default (spinning) is kept and the error cleared.
  if (cudaSetDeviceFlags(cudaDeviceScheduleBlockingSync) != cudaSuccess) (void)cudaGetLastError();
}

CudaRayCaster::~CudaRayCaster() = default;

void CudaRayCaster::resetTiming() {
  timing_ = {};
  impl_->builder.resetTiming();
}

const DeviceObstacleBuilder::Timing& CudaRayCaster::buildSplit() const { return impl_->builder.timing(); }

void CudaRayCaster::setBucketedEdges(bool on) { impl_->builder.setBucketedEdges(on); }

void CudaRayCaster::prepare(const std::vector<cspace::MeshTopology>& topology) {
  impl_->topology = &topology;
  // Built on the device, the builder owns the representatives there; the caster's own copy of
  // their vertices serves only the trees built on the host.
  if (deviceBuild_) return impl_->builder.prepare(topology);
  std::vector<double> all;
  impl_->xyzOffset.assign(topology.size(), 0);
  for (std::size_t g = 0; g < topology.size(); ++g) {
    impl_->xyzOffset[g] = all.size();
    all.insert(all.end(), topology[g].xyz.begin(), topology[g].xyz.end());
  }
  if (all.empty()) all.push_back(0);  // keep a valid device pointer
  impl_->xyz.upload(all);
}

bool CudaRayCaster::prefilter(const PrefilterInput& in, std::vector<PairTask>& out, TaskContext& ctx) {
  if (!devicePrefilter_) return false;
  prefilterOnDevice(in, out, ctx);
  return true;
}

namespace {

// Indices of the answers pass 1 left undecided.
template <class T>
std::vector<std::uint32_t> undecidedOf(const std::vector<T>& answers, T undecided) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < answers.size(); ++i)
    if (answers[i] == undecided) out.push_back(static_cast<std::uint32_t>(i));
  return out;
}

}  // namespace

// The host-built obstacles' own trees (CSpaceObject::nodes(), primitives in leaf order),
// concatenated and uploaded; node and primitive indices stay relative to their obstacle.
std::vector<DevJob> CudaRayCaster::uploadHostObstacles(const std::vector<CastJob>& jobs) {
  Impl& m = *impl_;
  std::vector<std::size_t> nodeBase(jobs.size()), primBase(jobs.size());
  std::size_t nNodes = 0, nPrims = 0;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    nodeBase[j] = nNodes;
    primBase[j] = nPrims;
    nNodes += jobs[j].cs.nodes().size();
    nPrims += jobs[j].cs.primitives().size();
  }
  std::vector<cspace::BvhNode> hNodes(std::max<std::size_t>(nNodes, 1));
  std::vector<cspace::CPrim> hPrims(std::max<std::size_t>(nPrims, 1));
  tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t j) {
    const auto& nodes = jobs[j].cs.nodes();
    const auto& prims = jobs[j].cs.primitives();
    std::copy(nodes.begin(), nodes.end(), hNodes.begin() + static_cast<std::ptrdiff_t>(nodeBase[j]));
    std::copy(prims.begin(), prims.end(), hPrims.begin() + static_cast<std::ptrdiff_t>(primBase[j]));
  });
  m.nodes.upload(hNodes);
  m.prims.upload(hPrims);
  std::vector<DevJob> views(jobs.size());
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    DevJob& d = views[j];
    d.nodes = jobs[j].cs.nodes().empty() ? nullptr : m.nodes.data() + nodeBase[j];
    d.prims = m.prims.data() + primBase[j];
    d.xyzA = m.xyz.data() + m.xyzOffset[static_cast<std::size_t>(jobs[j].groupA)];
    d.xyzB = m.xyz.data() + m.xyzOffset[static_cast<std::size_t>(jobs[j].groupB)];
    d.scale = jobs[j].cs.scale();
  }
  return views;
}

void CudaRayCaster::cast(std::vector<CastJob>& jobs, double delta, TaskContext&) {
  Impl& m = *impl_;
  if (!m.topology) throw Error("internal error: CudaRayCaster::cast before prepare");
  DISMANTLE_CUDA_CHECK(cudaSetDevice(m.device));  // the current device is per host thread
  if (!deviceBuild_) {
    const auto t0 = Clock::now();
    std::vector<DevJob> views = uploadHostObstacles(jobs);
    timing_.uploadSeconds += secondsSince(t0);
    return castQueries(jobs.data(), jobs.size(), std::move(views), delta);
  }
  // Built on the device: ranges of jobs whose kept primitives fit its memory. A range that keeps
  // more is split by what each job kept (known from the attempt), so device memory is bounded by
  // the capacity whatever the model, as long as one group pair fits.
  const std::uint64_t capacity = std::min(m.builder.primitiveCapacity(), primitiveLimit_);
  std::vector<std::pair<std::size_t, std::size_t>> ranges{{0, jobs.size()}};
  std::vector<std::uint32_t> kept;
  for (std::size_t r = 0; r < ranges.size(); ++r) {
    const auto [begin, end] = ranges[r];
    const auto t0 = Clock::now();
    std::optional<std::vector<DevJob>> views = m.builder.build(jobs.data() + begin, end - begin, capacity, kept);
    timing_.buildSeconds += secondsSince(t0);
    if (views) {
      castQueries(jobs.data() + begin, end - begin, std::move(*views), delta);
      continue;
    }
    ++timing_.splitBatches;
    if (end - begin == 1)
      throw Error("the C-space obstacle of part groups " + std::to_string(jobs[begin].groupA) + " and " +
                  std::to_string(jobs[begin].groupB) + " keeps " + std::to_string(kept[0]) +
                  " primitives, more than the GPU's memory holds (" + std::to_string(capacity) +
                  "); use --backend cpu for this model");
    std::uint64_t used = 0;
    std::size_t from = begin;
    for (std::size_t j = begin; j < end; ++j) {
      if (j > from && used + kept[j - begin] > capacity) {
        ranges.emplace_back(from, j);
        from = j;
        used = 0;
      }
      used += kept[j - begin];
    }
    ranges.emplace_back(from, end);
  }
}

// The queries of jobs[0, count) against their obstacles (views), both passes.
void CudaRayCaster::castQueries(CastJob* jobs, std::size_t count, std::vector<DevJob> hJobs, double delta) {
  Impl& m = *impl_;
  auto t0 = Clock::now();
  std::size_t nAny = 0, nFirst = 0;
  std::vector<std::size_t> anyBase(count), firstBase(count);
  for (std::size_t j = 0; j < count; ++j) {
    anyBase[j] = nAny;
    firstBase[j] = nFirst;
    nAny += jobs[j].anyHit.size();
    nFirst += jobs[j].firstStop.size();
  }
  std::vector<DevAnyHit> hAny(nAny);
  std::vector<DevFirstStop> hFirst(nFirst);
  tbb::parallel_for(std::size_t{0}, count, [&](std::size_t j) {
    for (std::size_t i = 0; i < jobs[j].anyHit.size(); ++i) {
      DevAnyHit& q = hAny[anyBase[j] + i];
      q.r = jobs[j].anyHit[i].r;
      for (int c = 0; c < 3; ++c) q.d[c] = jobs[j].anyHit[i].d[c];
      q.job = static_cast<int>(j);
      q.pad_ = 0;
    }
    for (std::size_t i = 0; i < jobs[j].firstStop.size(); ++i) {
      DevFirstStop& q = hFirst[firstBase[j] + i];
      const FirstStopQuery& s = jobs[j].firstStop[i];
      for (int c = 0; c < 3; ++c) q.o[c] = s.o[c], q.p[c] = s.p[c];
      q.lastStop = s.lastStop;
      q.job = static_cast<int>(j);
    }
  });
  timing_.bvhSeconds += secondsSince(t0);

  t0 = Clock::now();
  if (hJobs.empty()) hJobs.resize(1);
  m.jobs.upload(hJobs);
  m.anyHit.upload(hAny);
  m.firstStop.upload(hFirst);
  m.hit.allocate(nAny);
  m.first.allocate(nFirst);
  DISMANTLE_CUDA_CHECK(cudaDeviceSynchronize());
  timing_.uploadSeconds += secondsSince(t0);

  t0 = Clock::now();
  if (nAny) {
    anyHitFilteredKernel<<<gridFor(nAny), kBlock>>>(m.jobs.data(), m.anyHit.data(), nAny, m.hit.data());
    DISMANTLE_CUDA_CHECK_LAUNCH("anyHitFilteredKernel");
  }
  if (nFirst) {
    firstStopFilteredKernel<<<gridFor(nFirst), kBlock>>>(m.jobs.data(), m.firstStop.data(), nFirst, delta,
                                                         m.first.data());
    DISMANTLE_CUDA_CHECK_LAUNCH("firstStopFilteredKernel");
  }
  DISMANTLE_CUDA_CHECK(cudaDeviceSynchronize());
  timing_.kernelSeconds += secondsSince(t0);

  t0 = Clock::now();
  std::vector<std::uint8_t> hHit(nAny);
  std::vector<int> hFirstOut(nFirst);
  m.hit.download(hHit.data(), nAny);
  m.first.download(hFirstOut.data(), nFirst);
  timing_.downloadSeconds += secondsSince(t0);

  // Pass 2: the undecided queries, exactly, into the same answer arrays.
  t0 = Clock::now();
  const std::vector<std::uint32_t> anyLeft = undecidedOf(hHit, static_cast<std::uint8_t>(cspace::kUndecided));
  const std::vector<std::uint32_t> firstLeft = undecidedOf(hFirstOut, cspace::kStopUndecided);
  timing_.anyHitQueries += nAny;
  timing_.firstStopQueries += nFirst;
  timing_.anyHitExact += anyLeft.size();
  timing_.firstStopExact += firstLeft.size();
  if (!anyLeft.empty()) {
    m.anyUndecided.upload(anyLeft);
    anyHitExactKernel<<<gridFor(anyLeft.size()), kBlock>>>(m.jobs.data(), m.anyHit.data(), m.anyUndecided.data(),
                                                           anyLeft.size(), m.hit.data());
    DISMANTLE_CUDA_CHECK_LAUNCH("anyHitExactKernel");
  }
  if (!firstLeft.empty()) {
    m.firstUndecided.upload(firstLeft);
    firstStopExactKernel<<<gridFor(firstLeft.size()), kBlock>>>(m.jobs.data(), m.firstStop.data(),
                                                               m.firstUndecided.data(), firstLeft.size(), delta,
                                                               m.first.data());
    DISMANTLE_CUDA_CHECK_LAUNCH("firstStopExactKernel");
  }
  if (!anyLeft.empty() || !firstLeft.empty()) {
    DISMANTLE_CUDA_CHECK(cudaDeviceSynchronize());
    if (!anyLeft.empty()) m.hit.download(hHit.data(), nAny);
    if (!firstLeft.empty()) m.first.download(hFirstOut.data(), nFirst);
  }
  timing_.exactSeconds += secondsSince(t0);
  for (std::size_t j = 0; j < count; ++j) {
    jobs[j].hit.assign(hHit.begin() + static_cast<std::ptrdiff_t>(anyBase[j]),
                       hHit.begin() + static_cast<std::ptrdiff_t>(anyBase[j] + jobs[j].anyHit.size()));
    jobs[j].first.assign(hFirstOut.begin() + static_cast<std::ptrdiff_t>(firstBase[j]),
                         hFirstOut.begin() + static_cast<std::ptrdiff_t>(firstBase[j] + jobs[j].firstStop.size()));
  }
}

}  // namespace dismantle::gpu
