#pragma once
// One scene composition (issue 14) for the workbench's window and `dismantle render`: how the
// planning view turns a document into what the renderer draws — each part's look, the explosion
// preview's displacements (thesis §3.4.4.1) with its motion blur (§4.2.4.2) and guidelines, the
// plan's action arrows and the contact graph — and how a phase of the animation view (§4.2.5.3)
// is drawn: its actors red, earlier phases' partitions gone, guidelines along the paths.
#include <vector>

#include "engine/animation/phase_pose.h"
#include "engine/plan/explosion.h"
#include "engine/session/document.h"
#include "ui/render/motion_blur_params.h"
#include "ui/render/part_appearance.h"

namespace dismantle::ui {

class SceneRenderer;

struct PlanningScene {
  std::vector<PartAppearance> look;  // in: unmoved (appearance.h); out: as drawn, displaced
  bool explosion = false;            // needs doc.plan
  MotionBlurParams blur;             // the explosion preview's (others stay sharp)
  std::vector<int> selectedPartitions;
  int focus = 0;  // PartitionTree::kRoot
  bool contacts = false;  // needs doc.info
  bool zUp = false;       // the view's up axis: the explosion is laid out for its default camera
};

// The explosion every view shows (the workbench's preview, `render --view explosion`, the
// instructions' overview): laid out for the default camera, the iso preset of the view's up axis
// (issue 21 point 9: moved partitions apart on screen too, with that camera's perspective), so it
// stays put while the user orbits and is the same picture in all three.
// Apart with every perspective camera of that orientation that shows every part in a view up to
// kWidestAspect times as wide as it is tall (explosion_screen.h); wider views may bring parts near
// their left and right edges together.
constexpr double kWidestAspect = 2.0;
ExplosionParams explosionParams(bool zUp);
ExplosionLayout explosionOf(Document& doc, bool zUp);  // needs doc.plan

// Sets the scene's appearance, motion blur and overlay for the planning view; returns the
// explosion layout it displaced the parts by (empty when not exploded).
ExplosionLayout composePlanningScene(SceneRenderer& scene, Document& doc, PlanningScene& s);

// A phase of the animation view: `look` (the planning view's, unmoved) gets the phase's look with
// `offsets` (per part, may be empty), the guidelines of its preview when `guidelines`.
void composePhaseScene(SceneRenderer& scene, const Assembly& assembly, const AnimationPhase& phase,
                       std::vector<PartAppearance>& look, const std::vector<Vec3>& offsets, bool guidelines);

}  // namespace dismantle::ui
