#include "plan_replay_util.h"

#include <algorithm>
#include <set>

#include "engine/core/task.h"
#include "engine/preprocess/cspace/mesh_topology.h"
#include "engine/preprocess/pipeline.h"

namespace dismantle::test {

StaticInfo preprocessDefault(const Assembly& as, const std::string& name) {
  PreprocessParams params;
  params.backend = "cpu";
  NullTaskContext ctx;
  return preprocess(as, params, ctx, "test:" + name);
}

std::vector<PlacedShape> placedShrunkShapes(const Assembly& as, const StaticInfo& info) {
  std::vector<bool> solid(as.groups.size());
  for (std::size_t g = 0; g < as.groups.size(); ++g) solid[g] = cspace::buildTopology(info.shrunkShapes[g]).cullable;
  std::vector<PlacedShape> shapes;
  for (const Part& p : as.parts) shapes.push_back(placeShape(info.shrunkShapes[p.group], p.offset, solid[p.group]));
  return shapes;
}

std::string replay(const Planner& planner, const PlanResult& plan, const std::vector<PlacedShape>& shapes, double eta) {
  const PartitionTree& tree = planner.tree();
  std::set<int> removed;
  for (const SequenceStep& s : plan.sequence) {
    const PartitionNode& x = tree.node(s.partition);
    const std::vector<Vec3> legs = s.action.path(planner.info().delta);
    for (int q : tree.node(x.parent).parts) {
      if (std::binary_search(x.parts.begin(), x.parts.end(), q)) continue;
      if (removed.count(tree.childOfAncestorContaining(x.parent, tree.leafOf(q)))) continue;  // already out
      for (int i : x.parts) {
        Vec3 start = Vec3::Zero();
        for (std::size_t l = 0; l < legs.size(); ++l) {
          const bool last = l + 1 == legs.size();
          if (motionHits(shapes[i], start, shapes[q], legs[l], last ? SweepExtent::Ray : SweepExtent::Segment, eta))
            return planner.assembly().parts[i].name + " (leg " + std::to_string(l) + ") hits " +
                   planner.assembly().parts[q].name;
          start += legs[l];
        }
      }
    }
    removed.insert(s.partition);
  }
  return {};
}

}  // namespace dismantle::test
