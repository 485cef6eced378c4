#pragma once
// The static motion blur's two parameters (thesis §4.2.4.2), apart from the GL pass so settings
// and the command line can hold them.
#include <algorithm>

namespace dismantle::ui {

struct MotionBlurParams {
  static constexpr int kMaxFrames = 64;
  int frames = 0;            // N; 0 = no blur (the moved partitions drawn sharp at L_F)
  float persistence = 0.5f;  // 0..1: how much of the frames before each frame survives it
  bool operator==(const MotionBlurParams&) const = default;
  bool on() const { return frames > 0; }
  MotionBlurParams clamped() const {
    return {std::clamp(frames, 0, kMaxFrames), std::clamp(persistence, 0.0f, 1.0f)};
  }
};

// The preview's defaults (workbench, `dismantle render --view explosion`): 16 frames, so the
// ghosts of a part travelling a few times its own size still overlap; persistence 0.5, so the
// final place carries half the weight and reads as the partition itself, with a trail fading
// behind it (at 0.8 the final place gets a fifth and every moved part looks like glass).
inline constexpr MotionBlurParams kDefaultExplosionBlur{16, 0.5f};

}  // namespace dismantle::ui
