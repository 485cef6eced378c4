#pragma once
// Draws the animation view's visual cues (§4.2.5.4, see visual_cues.h) into a frame of the
// SceneRenderer, as its FrameExtra: per subject an occlusion query against the depth just
// drawn, then the rings on top (no depth test), then the close-up insets in the upper left.
// What it decided for each subject is kept for the state dump and the tests.
#include <memory>
#include <vector>

#include "ui/render/ring_renderer.h"
#include "ui/render/scene_renderer.h"
#include "ui/render/visual_cues.h"

namespace dismantle::ui {

inline const Eigen::Vector4f kCueRed{0.95f, 0.12f, 0.10f, 1.0f};

class CuePass {
 public:
  // The subjects of the next frames; the caller touch()es the scene when they change.
  void setSubjects(std::vector<CueSubject> subjects) { subjects_ = std::move(subjects); }
  const std::vector<CueSubject>& subjects() const { return subjects_; }
  // One per subject, as decided when the frame was last drawn.
  const std::vector<CueResult>& results() const { return results_; }
  // The FrameExtra body (needs a current GL context; creates its ring shader on first use).
  void draw(SceneRenderer& scene, const OrbitCamera& camera, int width, int height);

 private:
  std::vector<CueSubject> subjects_;
  std::vector<CueResult> results_;
  std::unique_ptr<RingRenderer> rings_;
};

}  // namespace dismantle::ui
