#pragma once
// Visual cues of the animation view (thesis §4.2.5.4, SPEC §5), tested every frame for each
// moving partition: when its bounding sphere projects to less than a tenth of the screen (its
// diameter against the larger viewport dimension) it gets a red ring billboard and a close-up
// picture-in-picture view; when it is big enough but fully occluded (no sample passes the depth
// test) the ring only. The ring encloses the projected sphere and has a radius of at least a
// tenth of the larger viewport dimension. The close-up camera looks along the main camera's
// viewing axis at the partition's initial place from 10·r, with a 40° field of view.
#include <Eigen/Core>
#include <vector>

#include "ui/render/camera.h"

namespace dismantle::ui {

enum class Cue { None, Ring, RingAndCloseUp };
const char* cueName(Cue cue);  // "none", "ring", "ring+closeup"

struct CueSubject {
  std::vector<int> parts;
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  // bounding sphere, where it is drawn now
  Eigen::Vector3f home = Eigen::Vector3f::Zero();    // bounding sphere centre at its initial place
  float radius = 0;
};

struct CueResult {
  Cue cue = Cue::None;
  float projectedDiameter = 0;  // pixels
  bool occluded = false;
  Eigen::Vector2f pixel = Eigen::Vector2f::Zero();  // projected centre (x right, y down, view pixels)
  float ringRadius = 0;                             // pixels, 0 without a ring
  bool inset = false;                               // its close-up is on screen (at most kMaxInsets)
};

inline constexpr float kSmallFraction = 0.1f;  // of the larger viewport dimension
inline constexpr float kCloseUpFovDeg = 40.0f;
inline constexpr float kCloseUpDistance = 10.0f;  // × the bounding sphere's radius
inline constexpr int kMaxInsets = 3;

// Radius in pixels of the sphere's projection in a view `height` pixels tall; infinite when the eye is
// inside the sphere.
float projectedRadius(const OrbitCamera& camera, const Eigen::Vector3f& centre, float radius, int height);
Cue chooseCue(float projectedDiameter, bool occluded, int width, int height);
float ringRadius(float projectedRadius, int width, int height);
OrbitCamera closeUpCamera(const OrbitCamera& main, const Eigen::Vector3f& home, float radius);

// Where close-up k sits in a width×height view: x, y (from the top left), w, h in pixels. The
// insets stack down the upper left corner, below the view's title line.
Eigen::Vector4f insetRect(int k, int width, int height);

}  // namespace dismantle::ui
