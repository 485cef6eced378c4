#include "engine/plan/explosion.h"

#include <algorithm>

namespace dismantle {

double explosionGap(const Aabb& box, const ExplosionParams& params, double diameter) {
  double breadth = 0;
  if (!box.empty()) {
    Vec3 size = box.hi - box.lo;
    std::sort(size.data(), size.data() + 3);
    breadth = size[1];
  }
  return std::max(params.spacing * diameter, params.ownSpacing * breadth);
}

ExplosionLayout layoutExplosion(const ExplosionInput& in, const ExplosionParams& params) {
  ExplosionLayout out;
  out.partOffset.assign(std::size_t(in.partCount), Vec3::Zero());
  Aabb bb = in.bb0;
  std::map<int, const SequenceStep*> stepOf;
  for (const SequenceStep& s : in.plan->sequence) stepOf[s.partition] = &s;
  std::optional<ScreenRecord> screen;
  if (params.view) screen.emplace(*params.view, in.partCount);
  std::vector<TravelInterval> blocked;
  for (const auto& layer : in.plan->layers) {
    std::vector<Aabb> placed;
    Aabb grown = bb;
    // Placement order within a layer: removal order.
    std::vector<int> order = layer;
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return std::make_pair(stepOf[a]->phase, a) < std::make_pair(stepOf[b]->phase, b); });
    for (int x : order) {
      const SequenceStep& s = *stepOf.at(x);
      const std::vector<int>& parts = in.parts.at(x);
      const std::vector<Vec3> path = s.action.path(in.delta);
      Vec3 offset = Vec3::Zero();
      for (std::size_t k = 0; k + 1 < path.size(); ++k) offset += path[k];
      const Vec3 u = path.empty() ? Vec3::UnitZ() : path.back().normalized();
      // The partition as displayed so far: its parts moved by the partitions below it, which are
      // in lower layers and placed already (partOffset holds exactly their offsets).
      Aabb home;
      if (in.partBoxes.empty()) {
        home = in.boxes.at(x);
      } else {
        for (int q : parts) home.extend(in.partBoxes[std::size_t(q)].translated(out.partOffset[std::size_t(q)]));
      }
      const Aabb box = home.translated(offset);
      // The thesis rule: clear of BB and of the layer's boxes placed so far, each grown by the gap.
      const Vec3 g = Vec3::Constant(explosionGap(box, params, in.diameter));
      blocked.clear();
      blocked.push_back(overlapInterval(box, u, Aabb{bb.lo - g, bb.hi + g}));
      for (const Aabb& p : placed) blocked.push_back(overlapInterval(box, u, Aabb{p.lo - g, p.hi + g}));
      double travel = firstFreeTravel(blocked);
      if (screen) {
        // Beyond it: also clear on screen of its own start and of every partition placed before,
        // in any layer, where at most screenTravel·L more travel gets it there
        // (explosion_screen.h). The 3D intervals stay in the list, so the stop is clear in 3D and
        // on screen at once.
        screen->select(parts);
        const std::size_t before = blocked.size();
        screen->blockedTravel(box, home, u, params.screenSpacing * in.diameter,
                              travel + params.screenTravel * in.diameter, blocked);
        if (blocked.size() > before) travel = firstFreeTravel(blocked);
      }
      offset += travel * u;
      out.partitionOffset[x] = offset;
      placed.push_back(home.translated(offset));
      grown.extend(placed.back());
      for (int q : parts) out.partOffset[std::size_t(q)] += offset;
      if (screen) screen->place(parts, placed.back());
    }
    bb = grown;
  }
  out.bounds = bb;
  return out;
}

}  // namespace dismantle
