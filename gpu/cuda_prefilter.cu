// Two passes per chunk of moving parts A: (1) one thread per pair (A, B) decides whether any
// sample, primary or stop is a box candidate (early exit) and appends the pair to a list;
// (2) one thread per listed pair writes its candidate masks, primary flags and stop ranges.
// The list is appended with an atomic counter, so the host sorts it by (a, b) afterwards.
#include "gpu/cuda_prefilter.h"

#include <algorithm>

#include "engine/preprocess/cspace/box_cspace_impl.h"
#include "gpu/cuda_check.h"
#include "gpu/device_buffer.h"

namespace dismantle::gpu {
namespace {

constexpr int kBlock = 128;

struct DevPart {
  double lo[3], hi[3];
  int fixed;
  int nSing, singOff;  // singular actions; singOff indexes sample directions (res² per action)
  int nDual, dualOff;  // dual actions; dualOff indexes the primary/secondary arrays
};

struct DevInput {
  const DevPart* parts;
  int np;
  const double* samples;  // 3 doubles per sample direction
  const double* dualP;    // 3 doubles per dual action
  const double* dualS;
  int res2;
  double delta;
  int stops;
  double pad;
};

__device__ inline cspace::BoxC pairBox(const DevInput& in, int a, int b) {
  return cspace::boxCSpace(in.parts[a].lo, in.parts[a].hi, in.parts[b].lo, in.parts[b].hi, in.pad);
}

__global__ void anyCandidateKernel(DevInput in, int aBegin, int aCount, unsigned long long* count, int2* pairs) {
  const std::size_t i = blockIdx.x * static_cast<std::size_t>(blockDim.x) + threadIdx.x;
  if (i >= static_cast<std::size_t>(aCount) * in.np) return;
  const int a = aBegin + static_cast<int>(i / in.np), b = static_cast<int>(i % in.np);
  const DevPart& pa = in.parts[a];
  if (a == b || pa.fixed) return;
  const cspace::BoxC c = pairBox(in, a, b);
  const double zero[3] = {0, 0, 0};
  bool any = false;
  for (int k = 0; k < pa.nSing * in.res2 && !any; ++k) any = cspace::boxRayHits(c, zero, in.samples + 3 * (pa.singOff * in.res2 + k));
  for (int k = 0; k < pa.nDual && !any; ++k) {
    const double* p = in.dualP + 3 * (pa.dualOff + k);
    const double* s = in.dualS + 3 * (pa.dualOff + k);
    int k0, k1;
    any = cspace::boxRayHits(c, zero, p) || cspace::boxStopRange(c, p, s, in.delta, in.stops, in.pad, k0, k1);
  }
  if (!any) return;
  const unsigned long long slot = atomicAdd(count, 1ull);
  pairs[slot] = make_int2(a, b);
}

__global__ void candidateDetailKernel(DevInput in, const int2* pairs, std::size_t count, int maxSing, int maxDual,
                                      SampleMask* sing, std::uint8_t* prim, int2* sec) {
  const std::size_t i = blockIdx.x * static_cast<std::size_t>(blockDim.x) + threadIdx.x;
  if (i >= count) return;
  const int a = pairs[i].x, b = pairs[i].y;
  const DevPart& pa = in.parts[a];
  const cspace::BoxC c = pairBox(in, a, b);
  const double zero[3] = {0, 0, 0};
  for (int k = 0; k < pa.nSing; ++k) {
    SampleMask m = 0;
    for (int j = 0; j < in.res2; ++j)
      if (cspace::boxRayHits(c, zero, in.samples + 3 * ((pa.singOff + k) * in.res2 + j))) m |= SampleMask{1} << j;
    sing[i * maxSing + k] = m;
  }
  for (int k = 0; k < pa.nDual; ++k) {
    const double* p = in.dualP + 3 * (pa.dualOff + k);
    const double* s = in.dualS + 3 * (pa.dualOff + k);
    prim[i * maxDual + k] = cspace::boxRayHits(c, zero, p) ? 1 : 0;
    int k0, k1;
    sec[i * maxDual + k] = cspace::boxStopRange(c, p, s, in.delta, in.stops, in.pad, k0, k1) ? make_int2(k0, k1) : make_int2(1, 0);
  }
}

unsigned gridFor(std::size_t count) { return static_cast<unsigned>((count + kBlock - 1) / kBlock); }

}  // namespace

void prefilterOnDevice(const PrefilterInput& in, std::vector<PairTask>& out, TaskContext& ctx) {
  const StaticInfo& info = *in.info;
  const int np = static_cast<int>(in.as->parts.size());
  const int res2 = info.params.res * info.params.res;
  std::vector<DevPart> parts(np);
  std::vector<double> samples, dualP, dualS;
  int maxSing = 1, maxDual = 1;
  for (int a = 0; a < np; ++a) {
    DevPart& d = parts[a];
    for (int c = 0; c < 3; ++c) d.lo[c] = (*in.boxes)[a].lo[c], d.hi[c] = (*in.boxes)[a].hi[c];
    d.fixed = info.fixed[a] ? 1 : 0;
    const PartActions& acts = info.actions[a];
    d.nSing = static_cast<int>(acts.singular.size());
    d.singOff = static_cast<int>(samples.size() / (3 * static_cast<std::size_t>(res2)));
    for (const std::vector<double>& dirs : (*in.sampleRays)[a]) samples.insert(samples.end(), dirs.begin(), dirs.end());
    d.nDual = static_cast<int>(acts.dual.size());
    d.dualOff = static_cast<int>(dualP.size() / 3);
    for (const DualAction& da : acts.dual)
      for (int c = 0; c < 3; ++c) dualP.push_back(da.primary[c]), dualS.push_back(da.secondary[c]);
    maxSing = std::max(maxSing, d.nSing);
    maxDual = std::max(maxDual, d.nDual);
  }
  samples.push_back(0), dualP.push_back(0), dualS.push_back(0);  // never empty buffers
  DeviceBuffer<DevPart> dParts(parts);
  DeviceBuffer<double> dSamples(samples), dP(dualP), dS(dualS);
  const DevInput din{dParts.data(), np, dSamples.data(), dP.data(), dS.data(), res2, info.delta, info.params.stops, in.pad};

  // Chunks of moving parts: at most ~8M pairs per chunk bounds the detail buffers (~4 GB).
  const int aChunk = std::max(1, static_cast<int>((8ull << 20) / static_cast<unsigned long long>(std::max(np, 1))));
  DeviceBuffer<unsigned long long> dCount(1);
  DeviceBuffer<int2> dPairs;
  DeviceBuffer<SampleMask> dSing;
  DeviceBuffer<std::uint8_t> dPrim;
  DeviceBuffer<int2> dSec;
  out.clear();
  for (int aBegin = 0; aBegin < np; aBegin += aChunk) {
    ctx.throwIfCancelled();
    const int aCount = std::min(aChunk, np - aBegin);
    const std::size_t total = static_cast<std::size_t>(aCount) * np;
    dPairs.allocate(total);
    dCount.fillBytes(0);
    anyCandidateKernel<<<gridFor(total), kBlock>>>(din, aBegin, aCount, dCount.data(), dPairs.data());
    DISMANTLE_CUDA_CHECK_LAUNCH("anyCandidateKernel");
    unsigned long long count = 0;
    dCount.download(&count, 1);
    if (count == 0) continue;
    dSing.allocate(count * maxSing);
    dPrim.allocate(count * maxDual);
    dSec.allocate(count * maxDual);
    candidateDetailKernel<<<gridFor(count), kBlock>>>(din, dPairs.data(), count, maxSing, maxDual, dSing.data(),
                                                      dPrim.data(), dSec.data());
    DISMANTLE_CUDA_CHECK_LAUNCH("candidateDetailKernel");
    std::vector<int2> hPairs(count);
    std::vector<SampleMask> hSing(count * maxSing);
    std::vector<std::uint8_t> hPrim(count * maxDual);
    std::vector<int2> hSec(count * maxDual);
    dPairs.download(hPairs.data(), count);
    dSing.download(hSing.data(), hSing.size());
    dPrim.download(hPrim.data(), hPrim.size());
    dSec.download(hSec.data(), hSec.size());
    std::vector<std::size_t> order(count);
    for (std::size_t i = 0; i < count; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return hPairs[x].x != hPairs[y].x ? hPairs[x].x < hPairs[y].x : hPairs[x].y < hPairs[y].y;
    });
    for (std::size_t i : order) {
      PairTask t;
      t.a = hPairs[i].x;
      t.b = hPairs[i].y;
      const PartActions& acts = info.actions[t.a];
      t.sing.assign(hSing.begin() + static_cast<std::ptrdiff_t>(i * maxSing),
                    hSing.begin() + static_cast<std::ptrdiff_t>(i * maxSing + acts.singular.size()));
      t.prim.assign(hPrim.begin() + static_cast<std::ptrdiff_t>(i * maxDual),
                    hPrim.begin() + static_cast<std::ptrdiff_t>(i * maxDual + acts.dual.size()));
      t.sec.resize(acts.dual.size());
      for (std::size_t k = 0; k < acts.dual.size(); ++k) t.sec[k] = {hSec[i * maxDual + k].x, hSec[i * maxDual + k].y};
      out.push_back(std::move(t));
    }
  }
}

}  // namespace dismantle::gpu
