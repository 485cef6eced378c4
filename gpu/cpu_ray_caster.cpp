#include <tbb/parallel_for.h>

#include "gpu/ray_caster.h"

namespace dismantle::gpu {

void CpuRayCaster::cast(std::vector<CastJob>& jobs, double delta) {
  tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t j) {
    CastJob& job = jobs[j];
    job.hit.resize(job.anyHit.size());
    for (std::size_t i = 0; i < job.anyHit.size(); ++i)
      job.hit[i] = job.cs.anyHit(job.anyHit[i].r, job.anyHit[i].d) ? 1 : 0;
    job.first.resize(job.firstStop.size());
    for (std::size_t i = 0; i < job.firstStop.size(); ++i) {
      const FirstStopQuery& q = job.firstStop[i];
      job.first[i] = job.cs.firstBlockedStop(q.o, q.p, delta, q.lastStop);
    }
  });
}

}  // namespace dismantle::gpu
