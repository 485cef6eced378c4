#pragma once
// Phase snapshots (thesis §4.2.5.1): one small picture per animation phase, rendered once into a
// texture — the remainders in the planning view's current style, the actors bright red and opaque
// at their initial place, the parts removed before left out — and shown in the animation view's
// strip. They are rendered again only when the plan changes (§4.2.6: "only recalculated by request").
#include <cstdint>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/animation/phase_pose.h"
#include "ui/render/camera.h"
#include "ui/render/part_appearance.h"
#include "ui/render/render_target.h"
#include "ui/render/scene_renderer.h"

namespace dismantle::ui {

class PhaseSnapshots {
 public:
  static constexpr int kWidth = 176, kHeight = 110;

  // Leaves the scene's parts with the look of the last phase: the caller gives them theirs back.
  // `camera` gives the viewing direction; each picture frames its own phase.
  void render(SceneRenderer& scene, const std::vector<AnimationPhase>& phases, const std::vector<PartAppearance>& look,
              const OrbitCamera& camera, const Assembly& assembly);
  std::size_t size() const { return targets_.size(); }
  GLuint texture(std::size_t k) const { return targets_[k].colorTexture(); }
  Image read(std::size_t k) const { return targets_[k].read(); }
  std::uint64_t renders() const { return renders_; }  // how many times render() ran

 private:
  std::vector<RenderTarget> targets_;
  std::uint64_t renders_ = 0;
};

}  // namespace dismantle::ui
