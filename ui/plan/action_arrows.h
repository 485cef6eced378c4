#pragma once
// 3D arrows for removal actions (§3.4.1.2, SPEC §5): one arrow for a singular action; two for a
// dual one, the first as long as the chosen stop (stop·Δ), the second from where the partition
// then is, with the free stops of the dual chain marked along the primary direction when known;
// an extended motion (§3.4.1.3) as its polyline from the partition's centre, joints marked, the
// last leg an arrow. Singular and dual arrows start on the partition's box, so they stay visible
// outside opaque parts.
#include <Eigen/Core>
#include <vector>

#include "engine/plan/plan_types.h"
#include "engine/session/plan_session.h"
#include "ui/render/overlay_renderer.h"

namespace dismantle::ui {

struct ArrowStyle {
  float radius = 1;     // shaft radius, world units
  float outLength = 1;  // length of the last arrow (the motion goes on to infinity)
  Eigen::Vector4f colour{1, 0.8f, 0.2f, 1};
};

// `stops` (dual only, may be null): per stop of the chain; free runs become thick green sleeves
// on the primary line, blocked reachable runs a thin red rail.
void addActionArrows(OverlayRenderer& overlay, const Aabb& box, const ChosenAction& action, double delta,
                     const ArrowStyle& style, const std::vector<StopState>* stops = nullptr);

// The motion a designation stands for, when planning has not chosen one (blocked, or not in the
// plan): the designated sample (else the nominal direction) and stop (else 0).
ChosenAction designatedMotion(const Designation& d, const PlanSession& session);

// The extended motion set on a partition, as an action to draw (empty legs: none set).
ChosenAction extendedMotion(const PartitionNode& node);

// Arrows of the plan overlay: every designated partition and every extended motion inside the
// focus partition (itself included), and the selected partitions' actions as the plan removes
// them (else as designated), a selected dual one with its free stops (at the phase the plan
// removes it, else with every sibling in place). `partOffset` (explosion
// preview) may be empty.
void addPlanArrows(OverlayRenderer& overlay, PlanSession& session, const std::vector<int>& selected,
                   const std::vector<Vec3>& partOffset, int focus = PartitionTree::kRoot);

}  // namespace dismantle::ui
