// The animation view's commands and its part of each frame (thesis §4.2.5): entering and leaving,
// stepping from preview to preview, animating a phase, the scene of a phase (its look, guidelines,
// cue subjects) and the snapshots. Drawing of the strip is in workbench_animation_ui.cpp.
#include <algorithm>

#include "ui/workbench/animation_view.h"
#include "ui/workbench/scene_composition.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {

const AnimationView& Workbench::animation() const { return *animation_; }

bool Workbench::animating() const { return animation_->stage() == AnimationView::Stage::Animating; }

void Workbench::setAnimation(bool on) {
  if (on == animationOn_) return;
  if (on) {
    if (const std::string why = nothingToAnimate(); !why.empty()) {
      log(LogEntry::Level::Warning, "animation view: " + why);
      return;
    }
    explosion_ = false;
    planningCamera_ = camera_;
    animationOn_ = true;
    animation_->sync(*doc_.plan, planEdits_);
    animation_->select(animation_->phase());
    scene_->setFrameExtra(
        [this](SceneRenderer& s, const OrbitCamera& c, int w, int h) { animation_->cues().draw(s, c, w, h); });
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

std::string Workbench::nothingToAnimate() {
  if (!doc_.plan) return "there is no plan yet (preprocess first)";
  const PlanResult& plan = doc_.plan->plan();
  if (!plan.phases.empty()) return {};
  const auto& nodes = doc_.plan->planner().tree().nodes();
  if (std::none_of(nodes.begin(), nodes.end(), [](const PartitionNode& n) { return n.alive && n.required; }))
    return "there is no plan yet (mark a part required)";
  // Issue 21: a part is required; say why that plan has nothing to show.
  if (!plan.solved)
    return "the plan is not solved (" + std::to_string(plan.problems.size()) +
           (plan.problems.size() == 1 ? " problem" : " problems") + ", see the Plan panel): nothing to animate";
  return "the plan removes nothing (the required parts are free where they are)";
}

void Workbench::selectPhase(int phase) {
  if (!animationOn_) return;
  animation_->select(phase);
  fitView(false);
}

void Workbench::nextPreview() {
  if (!animationOn_) return;
  const int before = animation_->phase();
  animation_->nextPreview();
  if (animation_->phase() != before) fitView(false);
}

void Workbench::previousPreview() {
  if (!animationOn_) return;
  const int before = animation_->phase();
  animation_->previousPreview();
  if (animation_->phase() != before) fitView(false);
}

void Workbench::animatePhase() {
  if (!animationOn_) return;
  const int before = animation_->phase();
  animation_->animate();
  if (animation_->phase() != before) fitView(false);
}

void Workbench::holdAnimation(double seconds) {
  if (animationOn_) animation_->hold(seconds);
}

float Workbench::viewAspect() const {
  const float h = viewportRect_.h - (animationOn_ ? kAnimationStripHeight : 0.0f);
  return h > 0 && viewportRect_.w > 0 ? viewportRect_.w / h : 1.6f;
}

void Workbench::updateAnimation(double dt) {
  if (!doc_.plan) {
    animation_->reset();
    return setAnimation(false);
  }
  if (animation_->sync(*doc_.plan, planEdits_)) {
    if (!animation_->current()) return setAnimation(false);  // the edit left no phases
    fitView(false);
  }
  if (animation_->snapshotsStale()) {
    animation_->snapshots().render(*scene_, animation_->phases(), planningAppearance(), camera_, *doc_.assembly);
    animation_->snapshotsDone();
    sceneDirty_ = true;  // the parts have the last snapshot's look
  }
  animation_->advance(dt);
  if (animation_->revision() == animationShown_ || sceneDirty_) return;
  // Only the clock moved: move the actors. A new phase or stage needs the whole scene.
  if (animation_->phase() != shownPhase_ || animating() != shownAnimating_)
    sceneDirty_ = true;
  else
    applyAnimationPose();
}

void Workbench::applyAnimationPose() {
  const std::vector<Vec3> offsets = animation_->offsets();
  for (std::size_t q = 0; q < offsets.size() && q < appearance_.size(); ++q)
    appearance_[q].displacement = offsets[q].cast<float>();
  scene_->parts()->setAppearance(appearance_);
  animation_->cues().setSubjects(cueSubjects(*animation_->current(), offsets));
  scene_->touch();
  animationShown_ = animation_->revision();
}

void Workbench::rebuildAnimationScene() {
  const AnimationPhase& ph = *animation_->current();
  appearance_ = planningAppearance();
  composePhaseScene(*scene_, *doc_.assembly, ph, appearance_, {}, animation_->stage() == AnimationView::Stage::Preview);
  // The floor as under the planning view (the explosion's too, when that view shows it).
  const Aabb exploded = explosion_ && doc_.plan ? explosions_->of(doc_, explosionFor()).bounds : Aabb{};
  placeGround(shownExtent(*doc_.assembly, appearance_, exploded, &ph));
  shownPhase_ = animation_->phase();
  shownAnimating_ = animating();
  applyAnimationPose();
}

}  // namespace dismantle::ui
