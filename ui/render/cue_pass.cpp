#include "ui/render/cue_pass.h"

#include <algorithm>
#include <cmath>

namespace dismantle::ui {

void CuePass::draw(SceneRenderer& scene, const OrbitCamera& camera, int width, int height) {
  if (!rings_) rings_ = std::make_unique<RingRenderer>();
  const float aspect = float(width) / float(std::max(height, 1));
  results_.assign(subjects_.size(), CueResult{});
  // Visibility first, against the scene alone: rings and insets must not hide anything.
  for (std::size_t i = 0; i < subjects_.size(); ++i) {
    const CueSubject& s = subjects_[i];
    CueResult& r = results_[i];
    const float projected = projectedRadius(camera, s.centre, s.radius, height);
    r.projectedDiameter = std::isfinite(projected) ? 2 * projected : 1e9f;
    camera.project(s.centre, float(width), float(height), r.pixel);
    r.occluded = !scene.anySamplePasses(s.parts, camera, aspect);
    r.cue = chooseCue(r.projectedDiameter, r.occluded, width, height);
    if (r.cue != Cue::None) r.ringRadius = ringRadius(0.5f * std::min(r.projectedDiameter, 1e6f), width, height);
  }
  const float line = std::max(3.0f, 0.0045f * float(std::max(width, height)));
  for (const CueResult& r : results_)
    if (r.cue != Cue::None)
      rings_->draw({r.pixel.x(), float(height) - r.pixel.y()}, r.ringRadius, line, kCueRed, width, height);
  // Close-ups: a red frame (it belongs to a ring), then the scene seen from the close-up camera.
  int insets = 0;
  glEnable(GL_SCISSOR_TEST);
  for (std::size_t i = 0; i < subjects_.size() && insets < kMaxInsets; ++i) {
    if (results_[i].cue != Cue::RingAndCloseUp) continue;
    const Eigen::Vector4f rect = insetRect(insets, width, height);
    if (rect.y() + rect.w() > float(height)) break;  // no room for another one
    ++insets;
    results_[i].inset = true;
    const int x = int(rect.x()), w = int(rect.z()), h = int(rect.w());
    const int y = height - int(rect.y()) - h;  // GL rows count from the bottom
    constexpr int kFrame = 2;
    glScissor(x - kFrame, y - kFrame, w + 2 * kFrame, h + 2 * kFrame);
    glClearColor(kCueRed.x(), kCueRed.y(), kCueRed.z(), 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(x, y, w, h);
    glViewport(x, y, w, h);
    glClear(GL_DEPTH_BUFFER_BIT);
    const CueSubject& s = subjects_[i];
    scene.drawPasses(closeUpCamera(camera, s.home, s.radius), float(w) / float(h));
  }
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, width, height);
}

}  // namespace dismantle::ui
