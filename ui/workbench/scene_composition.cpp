#include "ui/workbench/scene_composition.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "ui/plan/action_arrows.h"
#include "ui/plan/contact_graph.h"
#include "ui/plan/explosion_guidelines.h"
#include "ui/render/camera.h"
#include "ui/render/scene_renderer.h"
#include "ui/workbench/animation_view.h"

namespace dismantle::ui {

double ExplosionFor::laidOutWidth() const { return std::max(kWidestAspect, std::ceil(double(aspect))); }

bool ExplosionFor::operator==(const ExplosionFor& o) const {
  return zUp == o.zUp && preset == o.preset && laidOutWidth() == o.laidOutWidth();
}

ExplosionParams explosionParams(const ExplosionFor& view) {
  OrbitCamera camera;
  camera.zUp = view.zUp;
  camera.setPreset(view.preset);
  // The camera that draws it is a perspective one of this orientation: the points it shows lie
  // within the half field of view, tan(fov/2) up and that times the aspect across.
  const double tanY = std::tan(double(camera.fovYDeg) * 3.14159265358979 / 360.0);
  ExplosionParams params;
  params.view = ExplosionView{camera.right().cast<double>(), camera.up().cast<double>(), tanY * view.laidOutWidth(),
                              tanY};
  return params;
}

namespace {
std::atomic<std::uint64_t> gLaidOut{0};
}  // namespace

ExplosionLayout explosionOf(Document& doc, const ExplosionFor& view) {
  ++gLaidOut;
  return doc.plan->planner().explosion(explosionParams(view));
}

std::uint64_t explosionsLaidOut() { return gLaidOut; }

const ExplosionLayout& ExplosionCache::of(Document& doc, const ExplosionFor& view) {
  Planner& planner = doc.plan->planner();
  planner.plan();  // as the layout would: a plan computed again moves the count
  const std::uint64_t plans = planner.lastPlanStats().plans;
  if (planner_ != &planner || plans_ != plans) layouts_.clear();
  planner_ = &planner, plans_ = plans, last_ = view;
  for (const auto& [v, layout] : layouts_)
    if (v == view) return layout;
  if (layouts_.size() >= 16) layouts_.erase(layouts_.begin());  // views enough for every preset of both axes
  layouts_.emplace_back(view, explosionOf(doc, view));
  return layouts_.back().second;
}

ExplosionLayout explodeLook(Document& doc, const ExplosionFor& view, std::vector<PartAppearance>& look,
                            ExplosionCache* cache) {
  ExplosionLayout layout = cache ? cache->of(doc, view) : explosionOf(doc, view);
  for (std::size_t p = 0; p < layout.partOffset.size() && p < look.size(); ++p)
    look[p].displacement = layout.partOffset[p].cast<float>();
  return layout;
}

ExplosionLayout composePlanningScene(SceneRenderer& scene, Document& doc, PlanningScene& s) {
  ExplosionLayout layout;
  std::vector<Guideline> guidelines;
  const bool exploded = s.explosion && doc.plan;
  if (exploded) {
    layout = explodeLook(doc, s.explodeFor, s.look, s.layouts);
    guidelines = explosionGuidelines(*doc.plan, layout);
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

void addCorners(std::vector<Eigen::Vector3f>& points, const Aabb& b) {
  if (b.empty()) return;
  for (int k = 0; k < 8; ++k)
    points.emplace_back(float(k & 1 ? b.hi.x() : b.lo.x()), float(k & 2 ? b.hi.y() : b.lo.y()),
                        float(k & 4 ? b.hi.z() : b.lo.z()));
}

ShownExtent shownExtent(const Assembly& assembly, const std::vector<PartAppearance>& drawn, const Aabb& exploded,
                        const AnimationPhase* phase) {
  ShownExtent out;
  for (int p = 0; p < int(assembly.parts.size()) && p < int(drawn.size()); ++p)
    if (const PartAppearance& a = drawn[std::size_t(p)]; a.visible)
      addCorners(out.corners, assembly.partBox(p).translated(a.displacement.cast<double>()));
  std::vector<Vec3> paths;
  if (phase) paths = phaseFramePoints(*phase, assembly);
  for (const Vec3& v : paths) out.corners.push_back(v.cast<float>());
  for (const Eigen::Vector3f& c : out.corners) out.box.extend(c.cast<double>());
  if (out.corners.empty()) out.box = assembly.bbox;
  out.ground = assembly.bbox;
  out.ground.extend(exploded);
  for (const Vec3& v : paths) out.ground.extend(v);
  return out;
}

void frameShown(OrbitCamera& camera, const ShownExtent& shown, float aspect) {
  if (shown.corners.empty())
    camera.fit(shown.box, aspect);
  else
    camera.fit(shown.corners, aspect);
}

}  // namespace dismantle::ui
