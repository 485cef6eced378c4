#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>

#include "engine/core/error.h"
#include "engine/preprocess/cspace/ray_caster.h"

namespace dismantle::cspace {

namespace {
// Queries per parallel slice: long enough to amortise the scheduling, short enough that one
// large obstacle's queries spread over every core and a cancel is seen within milliseconds.
constexpr std::size_t kSlice = 256;
}  // namespace

void CpuRayCaster::cast(std::vector<CastJob>& jobs, double delta, TaskContext& ctx) {
  struct Slice {
    std::size_t job, begin, end;
    bool firstStop;
  };
  std::vector<Slice> slices;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    CastJob& job = jobs[j];
    job.hit.assign(job.anyHit.size(), 0);
    job.first.assign(job.firstStop.size(), -1);
    for (std::size_t i = 0; i < job.anyHit.size(); i += kSlice)
      slices.push_back({j, i, std::min(i + kSlice, job.anyHit.size()), false});
    for (std::size_t i = 0; i < job.firstStop.size(); i += kSlice)
      slices.push_back({j, i, std::min(i + kSlice, job.firstStop.size()), true});
  }
  std::atomic<bool> cancelled{false};
  tbb::parallel_for(std::size_t{0}, slices.size(), [&](std::size_t s) {
    if (cancelled.load(std::memory_order_relaxed)) return;
    if (ctx.cancelled()) {
      cancelled = true;
      return;
    }
    const Slice& sl = slices[s];
    CastJob& job = jobs[sl.job];
    for (std::size_t i = sl.begin; i < sl.end; ++i) {
      if (sl.firstStop) {
        const FirstStopQuery& q = job.firstStop[i];
        job.first[i] = job.cs.firstBlockedStop(q.o, q.p, delta, q.lastStop);
      } else {
        job.hit[i] = job.cs.anyHit(job.anyHit[i].r, job.anyHit[i].d) ? 1 : 0;
      }
    }
  });
  if (cancelled) throw Cancelled();
}

}  // namespace dismantle::cspace
