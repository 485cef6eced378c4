// `dump-state`'s "animation" object: the animation view's mode, phase, stage and clock, where its
// strip and snapshots are, and per actor of the phase shown where it is on screen and which
// visual cue it got (§4.2.5.4), so tests check the view without guessing from pixels alone.
#include <nlohmann/json.hpp>

#include "ui/workbench/workbench.h"

namespace dismantle::ui {
namespace {

nlohmann::json rectJson(const Rect& r) { return {r.x, r.y, r.w, r.h}; }

}  // namespace

void Workbench::animationState(nlohmann::json& j) const {
  nlohmann::json a;
  a["on"] = animationOn_;
  a["phases"] = animation_.phaseCount();
  a["phase"] = animation_.phase();
  a["stage"] = animation_.stage() == AnimationView::Stage::Animating ? "animating" : "preview";
  a["held"] = animation_.held();
  a["time"] = animation_.loopTime();
  a["period"] = animation_.period();
  a["snapshots"] = animation_.snapshots().size();
  a["snapshot_renders"] = animation_.snapshots().renders();
  a["view"] = rectJson(animationView_);
  a["strip"] = rectJson(stripRect_);
  a["snapshot_rects"] = nlohmann::json::array();
  for (const Rect& r : snapshotRects_) a["snapshot_rects"].push_back(rectJson(r));
  a["actors"] = nlohmann::json::array();
  const AnimationPhase* ph = animationOn_ ? animation_.current() : nullptr;
  if (ph && doc_.plan) {
    const std::vector<Vec3> offsets = animation_.offsets();
    const auto& results = animation_.cues().results();
    for (std::size_t i = 0; i < ph->actors.size(); ++i) {
      const PhaseActor& actor = ph->actors[i];
      nlohmann::json e;
      e["partition"] = doc_.plan->label(actor.partition);
      e["parts"] = nlohmann::json::array();
      for (int q : actor.parts) e["parts"].push_back(doc_.partName(q));
      const Vec3 o = actor.parts.empty() ? Vec3::Zero() : offsets[std::size_t(actor.parts.front())];
      e["offset"] = {o.x(), o.y(), o.z()};
      // Its box on screen (window pixels) where it is drawn now.
      const Aabb b = actor.home.translated(o);
      float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3f corner(float(c & 1 ? b.hi.x() : b.lo.x()), float(c & 2 ? b.hi.y() : b.lo.y()),
                                     float(c & 4 ? b.hi.z() : b.lo.z()));
        Eigen::Vector2f px;
        if (!camera_.project(corner, animationView_.w, animationView_.h, px)) continue;
        x0 = std::min(x0, px.x()), y0 = std::min(y0, px.y()), x1 = std::max(x1, px.x()), y1 = std::max(y1, px.y());
      }
      if (x1 >= x0)
        e["screen_box"] = {animationView_.x + x0, animationView_.y + y0, animationView_.x + x1, animationView_.y + y1};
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
