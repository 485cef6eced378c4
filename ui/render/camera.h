#pragma once
// The orbit camera of the planning view: orbit around a target, pan in the view plane, zoom
// towards the target, fit a box (whole assembly or selection). Angles in radians. The world's up
// axis is +Y or +Z (CAD exports are often Z-up): yaw and pitch are measured in a frame whose
// "up" is that axis, so presets, orbiting and the horizon stay upright either way.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "engine/geometry/types.h"

namespace dismantle::ui {

enum class ViewPreset { Iso, Front, Back, Left, Right, Top, Bottom };
enum class UpAxis { Auto, Y, Z };  // Auto: chosen from the model (see upAxisFor)
const char* upAxisName(UpAxis up);
bool parseUpAxis(const std::string& name, UpAxis& up);

class OrbitCamera {
 public:
  Eigen::Vector3f target = Eigen::Vector3f::Zero();
  bool zUp = false;     // world up is +Z (else +Y)
  float yaw = 0.6f;     // around the up axis; 0 looks along −Z (Y-up) or +Y (Z-up)
  float pitch = 0.45f;  // above the horizon
  float distance = 5.0f;
  float fovYDeg = 35.0f;
  float sceneRadius = 1.0f;  // for near/far planes
  // Parallel projection (CAD front/top views): the view volume is as tall as the perspective
  // frustum at the target, so switching keeps what is at the target the same size on screen.
  bool orthographic = false;

  Eigen::Vector3f eye() const;
  Eigen::Vector3f forward() const;  // unit, from eye to target
  Eigen::Vector3f right() const;
  Eigen::Vector3f up() const;
  Eigen::Vector3f worldUp() const { return zUp ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitY(); }
  Eigen::Matrix4f view() const;
  Eigen::Matrix4f projection(float aspect) const;

  // dx, dy in pixels of a viewport `height` pixels tall.
  void orbit(float dx, float dy);
  void pan(float dx, float dy, float height);
  void zoom(float steps);  // > 0 moves closer
  // Frames `box` (its corners) / the points, snugly with a small margin; keeps the viewing angle.
  void fit(const Aabb& box, float aspect);
  void fit(const std::vector<Eigen::Vector3f>& points, float aspect);
  void setPreset(ViewPreset preset);

  // World point → pixel (x right, y down) in a width×height viewport; false behind the eye.
  bool project(const Eigen::Vector3f& p, float width, float height, Eigen::Vector2f& pixel) const;
  // The pixel rectangle (x0, y0, x1, y1) around the box's projected corners in front of the eye;
  // empty when none is.
  std::optional<Eigen::Vector4f> screenBox(const Aabb& box, float width, float height) const;
};

}  // namespace dismantle::ui
