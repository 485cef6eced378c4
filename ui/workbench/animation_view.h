#pragma once
// The animation view (thesis §4.2.5, SPEC §5): the plan's animation phases one at a time, each as
// a static preview (§4.2.5.3: actors at the end of their paths, guidelines back to where they
// were) or as a looping animation of its removal paths (§4.2.5.2) until the user confirms it,
// with a strip of phase snapshots to choose from (§4.2.5.1) and visual cues for partitions that
// are small on screen or hidden (§4.2.5.4). This class holds the view's state and its clock;
// the Workbench draws it (workbench_animation*.cpp) and owns the camera.
#include <cstdint>
#include <vector>

#include "engine/animation/phase_pose.h"
#include "ui/render/cue_pass.h"
#include "ui/render/part_appearance.h"
#include "ui/workbench/phase_snapshots.h"

namespace dismantle {
class PlanSession;
}

namespace dismantle::ui {

// Red of the partitions that move in a phase (snapshots and the view alike), brighter than the
// required parts' red so a required actor still reads as moving.
inline const Eigen::Vector4f kActorRed{1.0f, 0.16f, 0.10f, 1.0f};
// Height of the snapshot strip under the 3D view (pixels): a snapshot, its label, padding.
inline constexpr float kAnimationStripHeight = PhaseSnapshots::kHeight + 44.0f;

// The look of a phase: `parts` as the planning view draws them, with the actors bright red and
// opaque, the parts removed in earlier phases hidden, and each part moved by `offsets` (per part,
// may be empty).
void applyPhaseLook(std::vector<PartAppearance>& parts, const AnimationPhase& phase, const std::vector<Vec3>& offsets);

// The animation phases of the session's current plan, with its Δ.
std::vector<AnimationPhase> phasesOf(PlanSession& session);
// The cue subjects of a phase (§4.2.5.4): each actor's bounding sphere where `offsets` (per part)
// shows it, and where it starts.
std::vector<CueSubject> cueSubjects(const AnimationPhase& phase, const std::vector<Vec3>& offsets);
// The preview's guidelines (§4.2.5.3), drawn as the explosion's are.
void addPhaseGuidelines(OverlayRenderer& overlay, const AnimationPhase& phase, double diameter);

class AnimationView {
 public:
  enum class Stage { Preview, Animating };

  // Rebuilds the phases when the plan is another one than last time (another session, or an edit
  // since). Returns whether it did; the phase index is kept where it still exists.
  bool sync(PlanSession& session, std::uint64_t planEdits);
  void reset();  // forget the phases (document closed)

  int phaseCount() const { return int(phases_.size()); }
  int phase() const { return phase_; }
  const AnimationPhase* current() const { return phase_ < phaseCount() ? &phases_[std::size_t(phase_)] : nullptr; }
  const std::vector<AnimationPhase>& phases() const { return phases_; }
  Stage stage() const { return stage_; }
  bool held() const { return held_; }

  // The preview of phase k (clamped). Space steps to the next one; Right animates the one shown,
  // and while it animates, Space or Right confirm it and move on to the next preview (§4.2.5.3).
  void select(int k);
  void nextPreview();
  void previousPreview();
  void animate();
  // Holds the animation of the current phase at time t (seconds of its loop; scripts, screenshots).
  void hold(double t);
  // Advances the clock by dt seconds while animating and not held. True when the pose changed.
  bool advance(double dt);

  // One loop of the animation: a short rest at the start, the longest path, a rest at the end.
  double period() const;
  double loopTime() const { return time_; }
  // Per part: where it is drawn now (the preview's end positions, or the animation at loopTime()).
  std::vector<Vec3> offsets() const;
  // Counts changes of what is shown (phase, stage, time): the Workbench redraws when it grows.
  std::uint64_t revision() const { return revision_; }

  CuePass& cues() { return cues_; }
  const CuePass& cues() const { return cues_; }
  PhaseSnapshots& snapshots() { return snapshots_; }
  const PhaseSnapshots& snapshots() const { return snapshots_; }
  bool snapshotsStale() const { return snapshotsStale_; }
  void snapshotsDone() { snapshotsStale_ = false; }

 private:
  std::vector<AnimationPhase> phases_;
  const PlanSession* session_ = nullptr;
  std::uint64_t planEdits_ = ~0ull;
  int phase_ = 0;
  Stage stage_ = Stage::Preview;
  double time_ = 0;
  bool held_ = false;
  std::uint64_t revision_ = 0;
  bool snapshotsStale_ = true;
  CuePass cues_;
  PhaseSnapshots snapshots_;
};

}  // namespace dismantle::ui
