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
  // The corners of each part's box: tighter than the assembly's box for shapes like the vise,
  // whose box is mostly empty at an angle.
  std::vector<Eigen::Vector3f> points;
  auto addBox = [&](const Aabb& b) {
    if (b.empty()) return;
    for (int k = 0; k < 8; ++k)
      points.emplace_back(float(k & 1 ? b.hi.x() : b.lo.x()), float(k & 2 ? b.hi.y() : b.lo.y()),
                          float(k & 4 ? b.hi.z() : b.lo.z()));
  };
  if (selectionOnly && !selection_.empty())
    for (int p : selection_) addBox(doc_.assembly->partBox(p));
  else if (animationOn_ && animation_->current())  // every path of the phase stays in view (§4.2.5.4)
    for (const Vec3& v : phaseFramePoints(*animation_->current(), *doc_.assembly)) points.push_back(v.cast<float>());
  else if (explosion_ && doc_.plan)
    addBox(explosionOf(doc_, camera_.zUp).bounds);  // the exploded parts, all of them
  else if (doc_.plan && focus_ != PartitionTree::kRoot) {
    // The focus partition (§4.2.2), with a margin: the snug fit is tuned for whole assemblies, and
    // the focus is seen inside its context with its arrows.
    Aabb box;
    for (int p : doc_.plan->planner().tree().node(focus_).parts) box.extend(doc_.assembly->partBox(p));
    const Vec3 margin = 0.15 * (box.hi - box.lo);
    if (!box.empty()) addBox(Aabb{box.lo - margin, box.hi + margin});
  } else
    for (int p = 0; p < doc_.partCount(); ++p) addBox(doc_.assembly->partBox(p));
  if (points.empty()) addBox(doc_.assembly->bbox);
  camera_.fit(points, viewAspect());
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
  fitView(false);
}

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
  PlanningScene s{planningAppearance(), explosion_, settings_.explosionBlur, selectedPartitions_, focus_,
                  showContacts_,        camera_.zUp};
  const ExplosionLayout layout = composePlanningScene(*scene_, doc_, s);
  appearance_ = std::move(s.look);
  placeGround(layout.bounds);  // the layout drawn, not laid out again (quadratic in the partitions)
}

void Workbench::placeGround(const Aabb& exploded) {
  if (!showGround_ || !doc_.hasModel()) return scene_->setGround(GroundPlane{});
  // Under the exploded parts too, so the preview never sinks through the floor.
  Aabb box = doc_.assembly->bbox;
  box.extend(exploded);
  if (animationOn_ && animation_->current())
    for (const Vec3& v : phaseFramePoints(*animation_->current(), *doc_.assembly)) box.extend(v);
  scene_->setGround(groundUnder(box, camera_.zUp));
}
}  // namespace dismantle::ui
