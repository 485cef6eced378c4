#include "ui/workbench/animation_view.h"

#include <algorithm>
#include <cmath>

#include "ui/plan/explosion_guidelines.h"
#include "engine/session/plan_session.h"

namespace dismantle::ui {
namespace {

// Rests of a loop: at the start, so the eye finds the partitions before they move; at the end,
// so their way out can be taken in before the loop starts over.
constexpr double kStartRest = 0.35, kEndRest = 0.8;

}  // namespace

void applyPhaseLook(std::vector<PartAppearance>& parts, const AnimationPhase& phase, const std::vector<Vec3>& offsets) {
  for (std::size_t q = 0; q < parts.size() && q < phase.role.size(); ++q) {
    PartAppearance& a = parts[q];
    switch (phase.role[q]) {
      case PhaseRole::Actor:
        a.colour = kActorRed;
        a.visible = true;
        break;
      case PhaseRole::Removed:
        a.visible = false;
        break;
      case PhaseRole::Remainder:
        break;
    }
    if (q < offsets.size()) a.displacement = offsets[q].cast<float>();
  }
}

std::vector<AnimationPhase> phasesOf(PlanSession& session) {
  PhaseModelInput in;
  in.plan = &session.plan();
  in.tree = &session.planner().tree();
  in.assembly = &session.assembly();
  in.delta = session.info().delta;
  return buildPhases(in);
}

std::vector<CueSubject> cueSubjects(const AnimationPhase& phase, const std::vector<Vec3>& offsets) {
  std::vector<CueSubject> out;
  for (const PhaseActor& a : phase.actors) {
    const Vec3 o = offsets.empty() || a.parts.empty() ? Vec3::Zero() : offsets[std::size_t(a.parts.front())];
    CueSubject s;
    s.parts = a.parts;
    s.home = a.home.center().cast<float>();
    s.centre = (a.home.center() + o).cast<float>();
    s.radius = float(0.5 * a.home.diagonal());  // the box's bounding sphere
    out.push_back(std::move(s));
  }
  return out;
}

void addPhaseGuidelines(OverlayRenderer& overlay, const AnimationPhase& phase, double diameter) {
  std::vector<Guideline> lines;
  const auto paths = phaseGuidelines(phase);
  for (std::size_t i = 0; i < paths.size() && i < phase.actors.size(); ++i)
    if (paths[i].size() >= 2) lines.push_back({phase.actors[i].partition, paths[i]});
  addExplosionGuidelines(overlay, lines, diameter);
}

bool AnimationView::sync(PlanSession& session, std::uint64_t planEdits) {
  if (&session == session_ && planEdits == planEdits_) return false;
  session_ = &session;
  planEdits_ = planEdits;
  phases_ = phasesOf(session);
  phase_ = std::clamp(phase_, 0, std::max(phaseCount() - 1, 0));
  stage_ = Stage::Preview;
  time_ = 0;
  held_ = false;
  snapshotsStale_ = true;
  ++revision_;
  return true;
}

void AnimationView::reset() {
  phases_.clear();
  session_ = nullptr;
  planEdits_ = ~0ull;
  phase_ = 0;
  stage_ = Stage::Preview;
  snapshotsStale_ = true;
  ++revision_;
}

void AnimationView::select(int k) {
  phase_ = std::clamp(k, 0, std::max(phaseCount() - 1, 0));
  stage_ = Stage::Preview;
  time_ = 0;
  held_ = false;
  ++revision_;
}

void AnimationView::nextPreview() { select(std::min(phase_ + 1, std::max(phaseCount() - 1, 0))); }

void AnimationView::previousPreview() { select(phase_ - 1); }

void AnimationView::animate() {
  if (stage_ == Stage::Animating) return nextPreview();  // confirmed
  if (!current()) return;
  stage_ = Stage::Animating;
  time_ = 0;
  held_ = false;
  ++revision_;
}

void AnimationView::hold(double t) {
  if (!current()) return;
  stage_ = Stage::Animating;
  time_ = std::clamp(t, 0.0, period());
  held_ = true;
  ++revision_;
}

bool AnimationView::advance(double dt) {
  if (stage_ != Stage::Animating || held_ || !current() || !(dt > 0)) return false;
  time_ = std::fmod(time_ + std::min(dt, 0.25), period());  // a stalled frame skips, it does not jump
  ++revision_;
  return true;
}

double AnimationView::period() const {
  const AnimationPhase* ph = current();
  return ph ? kStartRest + ph->duration + kEndRest : 0;
}

std::vector<Vec3> AnimationView::offsets() const {
  const AnimationPhase* ph = current();
  if (!ph) return {};
  if (stage_ == Stage::Preview) return previewOffsets(*ph);
  return phaseOffsets(*ph, time_ - kStartRest);
}

}  // namespace dismantle::ui
