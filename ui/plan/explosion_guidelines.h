#pragma once
// Guidelines of the explosion preview (SPEC §5, thesis §4.2.5.3): a thin dashed line from where
// each moved partition starts, along its removal path, to where the preview displays it, so a
// reader sees where a piece came from once it hangs in the air. A nested partition's line starts
// where its parent displays its home (it moved with the parent first), so each line shows that
// partition's own motion and the lines of a nest join up.
#include <Eigen/Core>
#include <vector>

#include "engine/plan/explosion.h"
#include "engine/session/plan_session.h"
#include "ui/render/overlay_renderer.h"

namespace dismantle::ui {

struct Guideline {
  int partition = 0;
  std::vector<Vec3> points;  // start (the home), the removal path's bends, the displayed place
};

// One per sequence partition the layout moves, in removal order.
std::vector<Guideline> explosionGuidelines(PlanSession& session, const ExplosionLayout& layout);

// Adds them as dashed tubes (radius a small fraction of the assembly's diameter) with a dot at
// each start.
void addExplosionGuidelines(OverlayRenderer& overlay, const std::vector<Guideline>& lines, double diameter);

}  // namespace dismantle::ui
