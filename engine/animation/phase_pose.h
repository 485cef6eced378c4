#pragma once
// The animation phases of a plan as the animation view shows them (thesis §4.2.5, SPEC §5): per
// phase its actors (the partitions removed in it) with their animation paths, which parts remain
// in the assembly meanwhile, and which were removed in earlier phases and are no longer drawn.
// Poses place each part at a time t of a phase; the phase preview (§4.2.5.3) is the pose at the
// end, every actor at its final animated position (no intersection tests, unlike the explosion).
#include <cstdint>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/plan/partition_tree.h"
#include "engine/plan/plan_types.h"
#include "engine/animation/animation_path.h"

namespace dismantle {

enum class PhaseRole : std::uint8_t {
  Remainder,  // still in the assembly during the phase (drawn in the current style)
  Actor,      // removed in this phase (drawn highlighted, moving along its path)
  Removed,    // removed in an earlier phase (not drawn)
};

struct PhaseActor {
  int partition = 0;
  std::vector<int> parts;  // ascending part index
  Aabb home;               // the parts' box at their initial place
  AnimationPath path;
};

struct AnimationPhase {
  std::vector<PhaseActor> actors;  // in removal order
  std::vector<PhaseRole> role;     // per part
  Aabb remainderBox;               // what the actors are removed from (their paths end clear of it)
  double duration = 0;             // the longest path (seconds)
};

struct PhaseModelInput {
  const PlanResult* plan = nullptr;
  const PartitionTree* tree = nullptr;
  const Assembly* assembly = nullptr;
  double delta = 0;        // Δ of the dual chains (a dual action's stop·Δ)
  PathTiming timing;       // speed 0: L / 4 per second (a path across the assembly in 4 s)
  double clearance = 0.1;  // paths end this far (fraction of L) clear of the remainders
};

// One AnimationPhase per plan.phases entry (the dependency layers in removal order, §3.4.2.2).
std::vector<AnimationPhase> buildPhases(const PhaseModelInput& in);

// Per part: its offset from its initial place at time t of the phase (clamped to the paths).
std::vector<Vec3> phaseOffsets(const AnimationPhase& phase, double t);
// The phase preview (§4.2.5.3): every actor at the end of its path.
inline std::vector<Vec3> previewOffsets(const AnimationPhase& phase) { return phaseOffsets(phase, phase.duration); }

// Points the camera must keep in view for the whole phase (§4.2.5.4): the remainders' part boxes
// and each actor's box at every corner of its path (the paths are straight between corners, so
// the boxes in between lie in their hull).
std::vector<Vec3> phaseFramePoints(const AnimationPhase& phase, const Assembly& assembly);

// Per actor: the guideline of the phase preview, from the centre of its initial place along its
// path to where the preview shows it.
std::vector<std::vector<Vec3>> phaseGuidelines(const AnimationPhase& phase);

}  // namespace dismantle
