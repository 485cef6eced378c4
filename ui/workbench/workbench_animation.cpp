// The animation view's commands and its part of each frame (thesis §4.2.5): entering and leaving,
// stepping from preview to preview, animating a phase, the scene of a phase (its look, guidelines,
// cue subjects) and the snapshots. Drawing of the strip is in workbench_animation_ui.cpp.
#include "ui/workbench/workbench.h"

namespace dismantle::ui {

void Workbench::setAnimation(bool on) {
  if (on == animationOn_) return;
  if (on) {
    if (!doc_.plan || doc_.plan->plan().phases.empty()) {
      log(LogEntry::Level::Warning, "animation view: there is no plan with phases yet (mark a part required)");
      return;
    }
    explosion_ = false;
    planningCamera_ = camera_;
    animationOn_ = true;
    animation_.sync(*doc_.plan, planEdits_);
    animation_.select(animation_.phase());
    scene_->setFrameExtra(
        [this](SceneRenderer& s, const OrbitCamera& c, int w, int h) { animation_.cues().draw(s, c, w, h); });
    updateAnimation(0);  // snapshots, before the scene below takes the phase's look
    fitView(false);
  } else {
    animationOn_ = false;
    scene_->setFrameExtra(nullptr);
    camera_ = planningCamera_;
  }
  shownPhase_ = -1;
  sceneDirty_ = true;
}

void Workbench::selectPhase(int phase) {
  if (!animationOn_) return;
  animation_.select(phase);
  fitView(false);
}

void Workbench::nextPreview() {
  if (!animationOn_) return;
  const int before = animation_.phase();
  animation_.nextPreview();
  if (animation_.phase() != before) fitView(false);
}

void Workbench::previousPreview() {
  if (!animationOn_) return;
  const int before = animation_.phase();
  animation_.previousPreview();
  if (animation_.phase() != before) fitView(false);
}

void Workbench::animatePhase() {
  if (!animationOn_) return;
  const int before = animation_.phase();
  animation_.animate();
  if (animation_.phase() != before) fitView(false);
}

void Workbench::holdAnimation(double seconds) {
  if (animationOn_) animation_.hold(seconds);
}

float Workbench::viewAspect() const {
  const float h = viewportRect_.h - (animationOn_ ? kAnimationStripHeight : 0.0f);
  return h > 0 && viewportRect_.w > 0 ? viewportRect_.w / h : 1.6f;
}

void Workbench::updateAnimation(double dt) {
  if (!doc_.plan) {
    animation_.reset();
    return setAnimation(false);
  }
  if (animation_.sync(*doc_.plan, planEdits_)) {
    if (!animation_.current()) return setAnimation(false);  // the edit left no phases
    fitView(false);
  }
  if (animation_.snapshotsStale()) {
    animation_.snapshots().render(*scene_, animation_.phases(), planningAppearance(), camera_, *doc_.assembly);
    animation_.snapshotsDone();
    sceneDirty_ = true;  // the parts have the last snapshot's look
  }
  animation_.advance(dt);
  if (animation_.revision() == animationShown_ || sceneDirty_) return;
  // Only the clock moved: move the actors. A new phase or stage needs the whole scene.
  if (animation_.phase() != shownPhase_ || animation_.stage() != shownStage_)
    sceneDirty_ = true;
  else
    applyAnimationPose();
}

void Workbench::applyAnimationPose() {
  const std::vector<Vec3> offsets = animation_.offsets();
  for (std::size_t q = 0; q < offsets.size() && q < appearance_.size(); ++q)
    appearance_[q].displacement = offsets[q].cast<float>();
  scene_->parts()->setAppearance(appearance_);
  animation_.cues().setSubjects(cueSubjects(*animation_.current(), offsets));
  scene_->touch();
  animationShown_ = animation_.revision();
}

void Workbench::rebuildAnimationScene() {
  const AnimationPhase& ph = *animation_.current();
  appearance_ = planningAppearance();
  applyPhaseLook(appearance_, ph, {});
  placeGround();
  OverlayRenderer& overlay = scene_->overlay();
  overlay.clear();
  // §4.2.5.3: guidelines from each actor's initial place along its path to where it is shown.
  if (animation_.stage() == AnimationView::Stage::Preview) addPhaseGuidelines(overlay, ph, doc_.assembly->diameter);
  shownPhase_ = animation_.phase();
  shownStage_ = animation_.stage();
  applyAnimationPose();
}

}  // namespace dismantle::ui
