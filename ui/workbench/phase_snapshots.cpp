#include "ui/workbench/phase_snapshots.h"

#include "ui/workbench/animation_view.h"

namespace dismantle::ui {

void PhaseSnapshots::render(SceneRenderer& scene, const std::vector<AnimationPhase>& phases,
                            const std::vector<PartAppearance>& look, const OrbitCamera& camera,
                            const Assembly& assembly) {
  ++renders_;
  targets_.resize(phases.size());
  for (std::size_t k = 0; k < phases.size(); ++k) {
    const AnimationPhase& ph = phases[k];
    std::vector<PartAppearance> parts = look;
    applyPhaseLook(parts, ph, {});
    for (PartAppearance& a : parts) a.selected = a.problem = false;  // a picture of the phase, not of the edit
    scene.parts()->setAppearance(parts);
    // Framed on what is drawn: the remainders and the actors where they start.
    std::vector<Eigen::Vector3f> points;
    for (std::size_t q = 0; q < ph.role.size(); ++q) {
      if (ph.role[q] == PhaseRole::Removed) continue;
      const Aabb b = assembly.partBox(int(q));
      for (int c = 0; c < 8; ++c)
        points.emplace_back(float(c & 1 ? b.hi.x() : b.lo.x()), float(c & 2 ? b.hi.y() : b.lo.y()),
                            float(c & 4 ? b.hi.z() : b.lo.z()));
    }
    OrbitCamera cam = camera;
    cam.fit(points, float(kWidth) / float(kHeight));
    RenderTarget& target = targets_[k];
    target.resize(kWidth, kHeight, scene.look().samples);
    target.bind();
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    scene.drawPasses(cam, float(kWidth) / float(kHeight), false);
    target.resolve();
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace dismantle::ui
