#pragma once
// One scene composition (issue 14) for the workbench's window and `dismantle render`: how the
// planning view turns a document into what the renderer draws — each part's look, the explosion
// preview's displacements (thesis §3.4.4.1) with its motion blur (§4.2.4.2) and guidelines, the
// plan's action arrows and the contact graph — and how a phase of the animation view (§4.2.5.3)
// is drawn: its actors red, earlier phases' partitions gone, guidelines along the paths — and
// what a view shows, which its camera frames and its floor stands under.
#include <cstdint>
#include <vector>

#include "engine/animation/phase_pose.h"
#include "engine/plan/explosion.h"
#include "engine/session/document.h"
#include "ui/render/camera.h"
#include "ui/render/motion_blur_params.h"
#include "ui/render/part_appearance.h"

namespace dismantle::ui {

class SceneRenderer;

class ExplosionCache;

// Which view an explosion is laid out for (issue 21 point 9): the orientation of a view preset
// of an up axis (the workbench's last chosen, which it keeps while the user orbits, so that the
// parts stay put; `render --camera`'s) and the view's width over its height.
// Views up to kWidestAspect wide share one layout; a wider one is laid out for the next whole
// ratio up (the workbench's splitters lay it out again only when the ratio passes a whole
// number).
constexpr double kWidestAspect = 2.0;
struct ExplosionFor {
  bool zUp = false;
  ViewPreset preset = ViewPreset::Iso;
  float aspect = 0;              // width / height; 0: the default, up to kWidestAspect
  double laidOutWidth() const;   // the aspect it is laid out for: max(kWidestAspect, ceil(aspect))
  bool operator==(const ExplosionFor& o) const;  // the same layout
};

struct PlanningScene {
  std::vector<PartAppearance> look;  // in: unmoved (appearance.h); out: as drawn, displaced
  bool explosion = false;            // needs doc.plan
  MotionBlurParams blur;             // the explosion preview's (others stay sharp)
  std::vector<int> selectedPartitions;
  int focus = 0;  // PartitionTree::kRoot
  bool contacts = false;  // needs doc.info
  ExplosionFor explodeFor;  // the view the explosion is laid out for
  // The window's, which keeps the layout it drew; none: laid out here.
  ExplosionCache* layouts = nullptr;
};

// The explosion every view shows (the workbench's preview, `render --view explosion`, the
// instructions' overview): laid out for that preset's camera (moved partitions apart on screen
// too, with its perspective), so it stays put while the user orbits and is the same picture in
// all three. Apart with every perspective camera of that orientation and field of view in a view
// up to laidOutWidth() times as wide as tall, framed or zoomed in, wherever it stands
// (explosion_screen.h); a part leaving along the line of sight stays over its start.
ExplosionParams explosionParams(const ExplosionFor& view);
ExplosionLayout explosionOf(Document& doc, const ExplosionFor& view);  // needs doc.plan
std::uint64_t explosionsLaidOut();  // by explosionOf in this process, so far (tests count them)

// The explosion of the document's plan for each view it was drawn for, laid out again only when
// the plan changed: the window's scene rebuild, its Fit All (F, the view presets) and its floor
// take the layout drawn instead of laying it out anew (the layout is quadratic in the
// partitions), and going back to a preset takes the one made for it.
class ExplosionCache {
 public:
  const ExplosionLayout& of(Document& doc, const ExplosionFor& view);  // explosionOf; needs doc.plan
  // Before another plan session: its planner may have the address of the one before.
  void clear() { planner_ = nullptr, layouts_.clear(); }
  // Whether the last layout asked for is this view's (the window's view resized past a whole
  // ratio, or another preset chosen, is drawn again).
  bool lastFor(const ExplosionFor& view) const { return !layouts_.empty() && last_ == view; }

 private:
  const Planner* planner_ = nullptr;
  std::uint64_t plans_ = 0;  // the planner's plan count (Planner::PlanStats) when laid out
  std::vector<std::pair<ExplosionFor, ExplosionLayout>> layouts_;  // of that plan, one per view
  ExplosionFor last_;
};

// The planning view's parts where it draws them: `look` displaced by explosionOf (needs doc.plan),
// `cache`'s when given; returns the layout.
ExplosionLayout explodeLook(Document& doc, const ExplosionFor& view, std::vector<PartAppearance>& look,
                            ExplosionCache* cache = nullptr);

// Sets the scene's appearance, motion blur and overlay for the planning view; returns the
// explosion layout it displaced the parts by (empty when not exploded).
ExplosionLayout composePlanningScene(SceneRenderer& scene, Document& doc, PlanningScene& s);

// A phase of the animation view: `look` (the planning view's, unmoved) gets the phase's look with
// `offsets` (per part, may be empty), the guidelines of its preview when `guidelines`.
void composePhaseScene(SceneRenderer& scene, const Assembly& assembly, const AnimationPhase& phase,
                       std::vector<PartAppearance>& look, const std::vector<Vec3>& offsets, bool guidelines);

// What a view shows, for its camera and its floor: the window's (Fit All, the ground) and
// `render`'s alike.
struct ShownExtent {
  // The corners of each visible part's box where it is drawn and, in a phase, of the boxes along
  // its actors' paths: the camera frames the whole phase, wherever the clock is, and snugly (an
  // explosion's bounds are mostly empty between the layers' boxes).
  std::vector<Eigen::Vector3f> corners;
  Aabb box;  // around the corners; the model's box when nothing is shown
  // What the floor goes under: the model's box, the explosion's bounds and the phase's paths, so
  // it stays put while parts are hidden or removed and the preview never sinks through it.
  Aabb ground;
};
// `drawn`: each part's look as drawn (visibility, displacement); `exploded`: the explosion's
// bounds, empty when none is drawn; `phase`: the animation phase shown, if any.
ShownExtent shownExtent(const Assembly& assembly, const std::vector<PartAppearance>& drawn, const Aabb& exploded,
                        const AnimationPhase* phase);
void addCorners(std::vector<Eigen::Vector3f>& points, const Aabb& box);  // its 8 corners; none when empty
// Fits the camera to what is shown (its corners, else its box), keeping the viewing angle.
void frameShown(OrbitCamera& camera, const ShownExtent& shown, float aspect);

}  // namespace dismantle::ui
