#pragma once
// 3D arrows for removal actions (§3.4.1.2, SPEC §5): one arrow for a singular action; two for a
// dual one, the first as long as the chosen stop (stop·Δ), the second from where the partition
// then is; a polyline of arrows for an extended motion. Arrows start on the partition's box, so
// they stay visible outside opaque parts.
#include <Eigen/Core>
#include <vector>

#include "engine/plan/plan_types.h"
#include "ui/plan/plan_session.h"
#include "ui/render/overlay_renderer.h"

namespace dismantle::ui {

struct ArrowStyle {
  float radius = 1;     // shaft radius, world units
  float outLength = 1;  // length of the last arrow (the motion goes on to infinity)
  Eigen::Vector4f colour{1, 0.8f, 0.2f, 1};
};

void addActionArrows(OverlayRenderer& overlay, const Aabb& box, const ChosenAction& action, double delta,
                     const ArrowStyle& style);

// The motion a designation stands for, when planning has not chosen one (blocked, or not in the
// plan): the designated sample (else the nominal direction) and stop (else 0).
ChosenAction designatedMotion(const Designation& d, const PlanSession& session);

// Arrows of the plan overlay: every designated partition, and the selected partitions' actions
// as the plan removes them (else as designated). `partOffset` (explosion preview) may be empty.
void addPlanArrows(OverlayRenderer& overlay, PlanSession& session, const std::vector<int>& selected,
                   const std::vector<Vec3>& partOffset);

}  // namespace dismantle::ui
