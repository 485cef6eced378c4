#include "ui/render/visual_cues.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dismantle::ui {

const char* cueName(Cue cue) {
  switch (cue) {
    case Cue::None:
      return "none";
    case Cue::Ring:
      return "ring";
    case Cue::RingAndCloseUp:
      return "ring+closeup";
  }
  return "?";
}

float projectedRadius(const OrbitCamera& camera, const Eigen::Vector3f& centre, float radius, int height) {
  const float depth = (centre - camera.eye()).dot(camera.forward());
  if (depth <= radius) return std::numeric_limits<float>::infinity();
  // The sphere's silhouette seen from its centre's depth: r / sqrt(z² − r²) in units of the
  // focal length, which is (h/2) / tan(fov/2) pixels.
  const float focal = 0.5f * float(height) / std::tan(camera.fovYDeg * 3.14159265f / 360.0f);
  return focal * radius / std::sqrt(depth * depth - radius * radius);
}

Cue chooseCue(float projectedDiameter, bool occluded, int width, int height) {
  if (projectedDiameter < kSmallFraction * float(std::max(width, height))) return Cue::RingAndCloseUp;
  return occluded ? Cue::Ring : Cue::None;
}

float ringRadius(float projected, int width, int height) {
  // Around the silhouette with a little air, and never smaller than a tenth of the screen.
  return std::max(1.08f * projected + 4.0f, kSmallFraction * float(std::max(width, height)));
}

OrbitCamera closeUpCamera(const OrbitCamera& main, const Eigen::Vector3f& home, float radius) {
  OrbitCamera c = main;  // same yaw, pitch and up axis: the same viewing axis
  c.target = home;
  c.fovYDeg = kCloseUpFovDeg;
  c.distance = kCloseUpDistance * std::max(radius, 1e-6f);
  return c;
}

Eigen::Vector4f insetRect(int k, int width, int height) {
  const float w = std::clamp(0.24f * float(width), 120.0f, 360.0f);
  const float h = std::round(w * 0.75f);
  const float top = 34.0f, gap = 10.0f;  // below the title text the workbench writes there
  return {12.0f, top + float(k) * (h + gap), std::round(w), std::min(h, float(height))};
}

}  // namespace dismantle::ui
