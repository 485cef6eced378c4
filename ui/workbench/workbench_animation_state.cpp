// `dump-state`'s "animation" object: the animation view's mode, phase, stage and clock, where its
// strip and snapshots are, and per actor of the phase shown where it is on screen and which
// visual cue it got (§4.2.5.4), so tests check the view without guessing from pixels alone.
#include <nlohmann/json.hpp>

#include "ui/workbench/animation_view.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {
namespace {

nlohmann::json rectJson(const Rect& r) { return {r.x, r.y, r.w, r.h}; }

}  // namespace

void Workbench::animationState(nlohmann::json& j) const {
  nlohmann::json a;
  a["on"] = animationOn_;
  a["phases"] = animation_->phaseCount();
  a["phase"] = animation_->phase();
  a["stage"] = animation_->stage() == AnimationView::Stage::Animating ? "animating" : "preview";
  a["held"] = animation_->held();
  a["time"] = animation_->loopTime();
  a["period"] = animation_->period();
  a["snapshots"] = animation_->snapshots().size();
  a["snapshot_renders"] = animation_->snapshots().renders();
  a["view"] = rectJson(animationView_);
  a["strip"] = rectJson(stripRect_);
  a["snapshot_rects"] = nlohmann::json::array();
  for (const Rect& r : snapshotRects_) a["snapshot_rects"].push_back(rectJson(r));
  a["actors"] = nlohmann::json::array();
  const AnimationPhase* ph = animationOn_ ? animation_->current() : nullptr;
  if (ph && doc_.plan) {
    const std::vector<Vec3> offsets = animation_->offsets();
    const auto& results = animation_->cues().results();
    for (std::size_t i = 0; i < ph->actors.size(); ++i) {
      const PhaseActor& actor = ph->actors[i];
      nlohmann::json e;
      e["partition"] = doc_.plan->label(actor.partition);
      e["parts"] = nlohmann::json::array();
      for (int q : actor.parts) e["parts"].push_back(doc_.partName(q));
      const Vec3 o = actor.parts.empty() ? Vec3::Zero() : offsets[std::size_t(actor.parts.front())];
      e["offset"] = {o.x(), o.y(), o.z()};
      // Its box on screen (window pixels) where it is drawn now.
      if (const auto s = camera_.screenBox(actor.home.translated(o), animationView_.w, animationView_.h))
        e["screen_box"] = {animationView_.x + s->x(), animationView_.y + s->y(), animationView_.x + s->z(),
                           animationView_.y + s->w()};
      if (i < results.size()) {
        const CueResult& r = results[i];
        e["cue"] = cueName(r.cue);
        e["projected_diameter"] = r.projectedDiameter;
        e["occluded"] = r.occluded;
        e["inset"] = r.inset;
        e["ring_radius"] = r.ringRadius;
        e["ring_centre"] = {animationView_.x + r.pixel.x(), animationView_.y + r.pixel.y()};
      }
      a["actors"].push_back(std::move(e));
    }
  }
  j["animation"] = std::move(a);
}

}  // namespace dismantle::ui
