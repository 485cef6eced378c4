#include "engine/preprocess/cspace/group_meaning.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <string>

#include "engine/core/error.h"

namespace dismantle::cspace {

void logGroupMeanings(const Assembly& as, const std::vector<MeshTopology>& topology, TaskContext& ctx) {
  std::size_t surfaces = 0;
  for (std::size_t g = 0; g < topology.size() && g < as.groups.size(); ++g) {
    if (topology[g].cullable) continue;
    ++surfaces;
    const PartGroup& group = as.groups[g];
    const std::string who = group.members.empty() ? std::string("?") : as.parts[group.members.front()].name;
    ctx.warn("part group " + std::to_string(g) + " ('" + who + "'): shrunk mesh " + topology[g].surfaceReason +
             ": a surface for blocking (it blocks only by crossing; overlap has no meaning there)");
  }
  if (surfaces > 0)
    ctx.warn("blocking: " + std::to_string(topology.size() - surfaces) + " part groups are solids, " +
             std::to_string(surfaces) + " surfaces (SPEC 3.6)");
}

std::vector<MeshTopology> groupTopologies(const Assembly& as, const StaticInfo& info, TaskContext& ctx) {
  std::vector<MeshTopology> topo(as.groups.size());
  std::atomic<bool> cancelled{false};
  tbb::parallel_for(std::size_t{0}, as.groups.size(), [&](std::size_t g) {
    if (cancelled.load() || ctx.cancelled()) {
      cancelled = true;
      return;
    }
    topo[g] = buildTopology(info.shrunkShapes[g]);
  });
  if (cancelled) throw Cancelled();
  logGroupMeanings(as, topo, ctx);
  return topo;
}

}  // namespace dismantle::cspace
