// What the 3D view shows and from where: render style, camera fits and presets, the up axis,
// and rebuilding the scene (appearance, explosion offsets, arrows, contact graph, ground) after
// anything it depends on changed.
#include "engine/io/model_key.h"
#include "ui/plan/focus.h"
#include "ui/workbench/animation_view.h"
#include "ui/workbench/scene_composition.h"
#include "ui/workbench/up_axis.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {

void Workbench::setStyle(RenderStyle style) {
  style_ = style;
  sceneDirty_ = true;
}

void Workbench::fitView(bool selectionOnly) {
  if (!doc_.hasModel()) return;
  const bool selection = selectionOnly && !selection_.empty();
  const bool focus =
      doc_.plan && focus_ != PartitionTree::kRoot && !explosion_ && !(animationOn_ && animation_->current());
  // What is shown, as `dismantle render` frames it (scene_composition.h).
  if (!selection && !focus) return frameShown(camera_, shownNow(), viewAspect());
  // The corners of each selected part's box, or of the focus partition's (§4.2.2) with a margin:
  // the snug fit is tuned for whole assemblies, and the focus is seen inside its context with its
  // arrows.
  std::vector<Eigen::Vector3f> points;
  if (selection) {
    for (int p : selection_) addCorners(points, doc_.assembly->partBox(p));
  } else {
    Aabb box;
    for (int p : doc_.plan->planner().tree().node(focus_).parts) box.extend(doc_.assembly->partBox(p));
    const Vec3 margin = 0.15 * (box.hi - box.lo);
    if (!box.empty()) addCorners(points, Aabb{box.lo - margin, box.hi + margin});
  }
  if (points.empty()) addCorners(points, doc_.assembly->bbox);
  camera_.fit(points, viewAspect());
}

ShownExtent Workbench::shownNow() {
  std::vector<PartAppearance> look = planningAppearance();
  if (animationOn_ && animation_->current()) {
    applyPhaseLook(look, *animation_->current(), {});  // where the phase starts: its paths are framed
    return shownExtent(*doc_.assembly, look, Aabb{}, animation_->current());
  }
  // The layout the scene was drawn with, unless the plan or the up axis changed since.
  const Aabb exploded =
      explosion_ && doc_.plan ? explodeLook(doc_, explosionFor(), look, explosions_.get()).bounds : Aabb{};
  return shownExtent(*doc_.assembly, look, exploded, nullptr);
}

void Workbench::applyUpAxis() {
  const UpAxis up = upAxis_ != UpAxis::Auto ? upAxis_ : doc_.hasModel() ? upAxisFor(*doc_.assembly) : UpAxis::Y;
  camera_.zUp = up == UpAxis::Z;
}

void Workbench::setUpAxis(UpAxis up) {
  upAxis_ = up;
  if (doc_.hasModel() && !doc_.modelHash.empty()) {
    if (up == UpAxis::Auto)
      settings_.upAxisByModel.erase(contentOfKey(doc_.modelHash));
    else if (settings_.upAxisByModel.size() < 500)
      settings_.upAxisByModel[contentOfKey(doc_.modelHash)] = upAxisName(up);
  }
  applyUpAxis();
  fitView(false);
  sceneDirty_ = true;
}

void Workbench::setViewPreset(ViewPreset preset) {
  camera_.setPreset(preset);
  // The explosion is laid out for the preset's camera (a front view of the iso layout drew parts
  // over one another), and stays so while the user orbits from there.
  explosionPreset_ = preset;
  sceneDirty_ = true;
  fitView(false);
}

ExplosionFor Workbench::explosionFor() const { return {camera_.zUp, explosionPreset_, viewAspect()}; }

void Workbench::requestScreenshot(const std::string& path) { screenshotRequests_.push_back(path); }

std::vector<PartAppearance> Workbench::planningAppearance() const {
  AppearanceInput in;
  in.style = style_;
  in.requiredRed = !animationOn_;
  in.selection = selection_;
  in.hidden = hidden_;
  if (doc_.plan) {
    in.involved = doc_.plan->involvedParts();
    if (previewedSuggestion_ >= 0) in.problem = doc_.plan->suggestionParts(std::size_t(previewedSuggestion_));
    else if (showProblems_) in.problem = doc_.plan->problemParts();  // the diagnosis, outlined
    if (focus_ != PartitionTree::kRoot) {
      in.inFocus = partsInFocus(doc_.plan->planner().tree(), focus_);
      in.focusChild = childIndexInFocus(doc_.plan->planner().tree(), focus_);
    }
  }
  return computeAppearance(doc_, in);
}

void Workbench::rebuildScene() {
  applySection();
  if (!doc_.hasModel()) return scene_->setGround(GroundPlane{});  // closed: no floor under nothing
  if (animationOn_ && animation_->current()) return rebuildAnimationScene();
  // As `dismantle render` composes it (scene_composition.h); the explosion preview (§3.4.4.1).
  PlanningScene s{planningAppearance(), explosion_,  settings_.explosionBlur, selectedPartitions_, focus_,
                  showContacts_,        explosionFor(), explosions_.get()};
  const ExplosionLayout layout = composePlanningScene(*scene_, doc_, s);
  appearance_ = std::move(s.look);
  // The layout drawn, not laid out again (quadratic in the partitions).
  placeGround(shownExtent(*doc_.assembly, appearance_, layout.bounds, nullptr));
}

void Workbench::placeGround(const ShownExtent& shown) {
  scene_->setGround(showGround_ && doc_.hasModel() ? groundUnder(shown.ground, camera_.zUp) : GroundPlane{});
}
}  // namespace dismantle::ui
