#include "ui/workbench/scene_composition.h"

#include <cmath>

#include "ui/plan/action_arrows.h"
#include "ui/plan/contact_graph.h"
#include "ui/plan/explosion_guidelines.h"
#include "ui/render/camera.h"
#include "ui/render/scene_renderer.h"
#include "ui/workbench/animation_view.h"

namespace dismantle::ui {

ExplosionParams explosionParams(bool zUp) {
  OrbitCamera camera;
  camera.zUp = zUp;
  camera.setPreset(ViewPreset::Iso);
  // The camera that draws it is a perspective one that shows every part (the render's frames
  // them, the workbench's preview opens framed): its points lie within the half field of view,
  // tan(fov/2) up and that times the aspect across, for views up to kWidestAspect wide.
  const double tanY = std::tan(double(camera.fovYDeg) * 3.14159265358979 / 360.0);
  ExplosionParams params;
  params.view = ExplosionView{camera.right().cast<double>(), camera.up().cast<double>(), tanY * kWidestAspect, tanY};
  return params;
}

ExplosionLayout explosionOf(Document& doc, bool zUp) { return doc.plan->planner().explosion(explosionParams(zUp)); }

ExplosionLayout composePlanningScene(SceneRenderer& scene, Document& doc, PlanningScene& s) {
  ExplosionLayout layout;
  std::vector<Guideline> guidelines;
  const bool exploded = s.explosion && doc.plan;
  if (exploded) {
    layout = explosionOf(doc, s.zUp);
    guidelines = explosionGuidelines(*doc.plan, layout);
    for (std::size_t p = 0; p < layout.partOffset.size() && p < s.look.size(); ++p)
      s.look[p].displacement = layout.partOffset[p].cast<float>();
  }
  // Only the explosion preview is blurred: displacements elsewhere (animation) stay sharp.
  scene.setMotionBlur(exploded ? s.blur.clamped() : MotionBlurParams{});
  scene.parts()->setAppearance(s.look);
  OverlayRenderer& overlay = scene.overlay();
  overlay.clear();
  if (doc.plan) addPlanArrows(overlay, *doc.plan, s.selectedPartitions, layout.partOffset, s.focus);
  addExplosionGuidelines(overlay, guidelines, doc.assembly->diameter);
  if (s.contacts && doc.info) addContactGraph(overlay, *doc.assembly, *doc.info);
  return layout;
}

void composePhaseScene(SceneRenderer& scene, const Assembly& assembly, const AnimationPhase& phase,
                       std::vector<PartAppearance>& look, const std::vector<Vec3>& offsets, bool guidelines) {
  applyPhaseLook(look, phase, offsets);
  scene.parts()->setAppearance(look);
  OverlayRenderer& overlay = scene.overlay();
  overlay.clear();
  // §4.2.5.3: guidelines from each actor's initial place along its path to where it is shown.
  if (guidelines) addPhaseGuidelines(overlay, phase, assembly.diameter);
}

}  // namespace dismantle::ui
