#include "engine/animation/phase_pose.h"

#include <algorithm>
#include <map>

namespace dismantle {
namespace {

void addCorners(std::vector<Vec3>& out, const Aabb& b) {
  if (b.empty()) return;
  for (int k = 0; k < 8; ++k)
    out.emplace_back(k & 1 ? b.hi.x() : b.lo.x(), k & 2 ? b.hi.y() : b.lo.y(), k & 4 ? b.hi.z() : b.lo.z());
}

}  // namespace

std::vector<AnimationPhase> buildPhases(const PhaseModelInput& in) {
  const PlanResult& plan = *in.plan;
  const PartitionTree& tree = *in.tree;
  const Assembly& as = *in.assembly;
  const std::size_t partCount = as.parts.size();
  std::map<int, const SequenceStep*> stepOf;
  for (const SequenceStep& s : plan.sequence) stepOf[s.partition] = &s;
  // The last phase a part moves in: a part of a removed partition whose child is taken off it
  // later (§3.4.2.1 observes such children) is on screen until that child's phase.
  std::vector<int> lastPhase(partCount, -1);
  for (const SequenceStep& s : plan.sequence)
    for (int q : tree.node(s.partition).parts) lastPhase[std::size_t(q)] = std::max(lastPhase[std::size_t(q)], s.phase);

  PathTiming timing = in.timing;
  if (!(timing.speed > 0)) timing.speed = std::max(as.diameter, 1e-9) / 4.0;
  std::vector<AnimationPhase> phases(plan.phases.size());
  for (std::size_t k = 0; k < plan.phases.size(); ++k) {
    AnimationPhase& ph = phases[k];
    ph.role.assign(partCount, PhaseRole::Removed);
    for (std::size_t q = 0; q < partCount; ++q)
      if (lastPhase[q] < 0 || lastPhase[q] >= int(k)) ph.role[q] = PhaseRole::Remainder;
    // An actor taken off a partition removed earlier is taken off what is left of that partition,
    // which stays on screen for the phase.
    for (int x : plan.phases[k]) {
      const int parent = tree.node(x).parent;
      if (parent > PartitionTree::kRoot && tree.valid(parent))
        for (int q : tree.node(parent).parts) ph.role[std::size_t(q)] = PhaseRole::Remainder;
    }
    for (int x : plan.phases[k]) {
      PhaseActor a;
      a.partition = x;
      a.parts = tree.node(x).parts;
      for (int q : a.parts) {
        ph.role[std::size_t(q)] = PhaseRole::Actor;
        a.home.extend(as.partBox(q));
      }
      ph.actors.push_back(std::move(a));
    }
    for (std::size_t q = 0; q < partCount; ++q)
      if (ph.role[q] == PhaseRole::Remainder) ph.remainderBox.extend(as.partBox(int(q)));
    // With nothing left (the last phase of a complete disassembly) the actors leave the assembly's box.
    const Aabb from = ph.remainderBox.empty() ? as.bbox : ph.remainderBox;
    const Vec3 margin = Vec3::Constant(in.clearance * as.diameter);
    const Aabb clearOf{from.lo - margin, from.hi + margin};
    for (PhaseActor& a : ph.actors) {
      const auto it = stepOf.find(a.partition);
      if (it == stepOf.end()) continue;  // not in the pruned sequence: it stays put
      a.path = AnimationPath(
          finiteRemovalPath(it->second->action, in.delta, a.home, clearOf, 2 * in.clearance * as.diameter), timing);
      ph.duration = std::max(ph.duration, a.path.duration());
    }
  }
  return phases;
}

std::vector<Vec3> phaseOffsets(const AnimationPhase& phase, double t) {
  std::vector<Vec3> out(phase.role.size(), Vec3::Zero());
  for (const PhaseActor& a : phase.actors) {
    const Vec3 o = a.path.at(t);
    for (int q : a.parts) out[std::size_t(q)] = o;
  }
  return out;
}

std::vector<Vec3> phaseFramePoints(const AnimationPhase& phase, const Assembly& assembly) {
  std::vector<Vec3> out;
  for (std::size_t q = 0; q < phase.role.size(); ++q)
    if (phase.role[q] == PhaseRole::Remainder) addCorners(out, assembly.partBox(int(q)));
  for (const PhaseActor& a : phase.actors)
    for (const Vec3& c : a.path.corners()) addCorners(out, a.home.translated(c));
  return out;
}

std::vector<std::vector<Vec3>> phaseGuidelines(const AnimationPhase& phase) {
  std::vector<std::vector<Vec3>> out;
  for (const PhaseActor& a : phase.actors) {
    std::vector<Vec3> line;
    for (const Vec3& c : a.path.corners()) line.push_back(a.home.center() + c);
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace dismantle
