#include "ui/render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

namespace dismantle::ui {
namespace {
constexpr float kPi = 3.14159265358979f;
}

const char* upAxisName(UpAxis up) {
  switch (up) {
    case UpAxis::Auto:
      return "auto";
    case UpAxis::Y:
      return "y";
    case UpAxis::Z:
      return "z";
  }
  return "?";
}

bool parseUpAxis(const std::string& name, UpAxis& up) {
  for (UpAxis u : {UpAxis::Auto, UpAxis::Y, UpAxis::Z})
    if (name == upAxisName(u)) {
      up = u;
      return true;
    }
  return false;
}

Eigen::Vector3f OrbitCamera::forward() const {
  // In the Y-up frame; for Z-up the frame maps (x, y, z) to (x, −z, y): front looks along +Y.
  const Eigen::Vector3f back(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  if (zUp) return -Eigen::Vector3f(back.x(), -back.z(), back.y());
  return -back;
}
Eigen::Vector3f OrbitCamera::eye() const { return target - distance * forward(); }
Eigen::Vector3f OrbitCamera::right() const { return forward().cross(worldUp()).normalized(); }
Eigen::Vector3f OrbitCamera::up() const { return right().cross(forward()).normalized(); }

Eigen::Matrix4f OrbitCamera::view() const {
  const Eigen::Vector3f f = forward(), r = right(), u = up(), e = eye();
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Eigen::Matrix4f OrbitCamera::projection(float aspect) const {
  // Near/far hug the scene so depth precision is spent where the parts are.
  const float far = distance + 4.0f * sceneRadius;
  const float near = std::max(far * 1e-4f, distance - 4.0f * sceneRadius);
  const float t = 1.0f / std::tan(fovYDeg * kPi / 360.0f);
  Eigen::Matrix4f p = Eigen::Matrix4f::Zero();
  if (orthographic) {
    const float s = t / std::max(distance, 1e-9f);  // 1 / half-height at the target
    p(0, 0) = s / std::max(aspect, 1e-6f);
    p(1, 1) = s;
    p(2, 2) = -2.0f / (far - near);
    p(2, 3) = -(far + near) / (far - near);
    p(3, 3) = 1.0f;
    return p;
  }
  p(0, 0) = t / std::max(aspect, 1e-6f);
  p(1, 1) = t;
  p(2, 2) = -(far + near) / (far - near);
  p(2, 3) = -2.0f * far * near / (far - near);
  p(3, 2) = -1.0f;
  return p;
}

void OrbitCamera::orbit(float dx, float dy) {
  yaw -= dx * 0.008f;
  pitch = std::clamp(pitch + dy * 0.008f, -1.55f, 1.55f);
}

void OrbitCamera::pan(float dx, float dy, float height) {
  // One pixel moves the target by the size of a pixel at the target's depth.
  const float perPixel = 2.0f * distance * std::tan(fovYDeg * kPi / 360.0f) / std::max(height, 1.0f);
  target += (-dx * right() + dy * up()) * perPixel;
}

void OrbitCamera::zoom(float steps) { distance = std::max(distance * std::pow(0.88f, steps), 1e-5f); }

void OrbitCamera::fit(const Aabb& box, float aspect) {
  if (box.empty()) return;
  std::vector<Eigen::Vector3f> corners;
  for (int k = 0; k < 8; ++k)
    corners.emplace_back(float(k & 1 ? box.hi.x() : box.lo.x()), float(k & 2 ? box.hi.y() : box.lo.y()),
                         float(k & 4 ? box.hi.z() : box.lo.z()));
  fit(corners, aspect);
}

void OrbitCamera::fit(const std::vector<Eigen::Vector3f>& points, float aspect) {
  if (points.empty()) return;
  // Centre what is seen: the middle of the points' extent across the view (as a parallel
  // projection sees it; close enough at a 35° field of view).
  const Eigen::Vector3f f = forward(), r = right(), u = up();
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector3f q(p.dot(r), p.dot(u), p.dot(f));
    lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  }
  const Eigen::Vector3f mid = 0.5f * (lo + hi);
  target = mid.x() * r + mid.y() * u + mid.z() * f;
  const float radius = std::max(0.5f * (hi - lo).norm(), 1e-6f);
  // The nearest distance at which every point is inside the view, with a margin. A bounding
  // sphere frames long or flat assemblies too loosely (or, scaled down to compensate, cuts off
  // the ends of a long row of parts).
  constexpr float kMargin = 0.92f;  // of the half-width and half-height
  const float tanY = std::tan(fovYDeg * kPi / 360.0f) * kMargin;
  const float tanX = tanY * std::max(aspect, 1e-3f);
  float d = 0;
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector3f o = p - target;
    // Depth of the point is distance + o·f (f points into the screen), and it must be in front.
    d = std::max({d, std::abs(o.dot(r)) / tanX - o.dot(f), std::abs(o.dot(u)) / tanY - o.dot(f),
                  radius * 1e-3f - o.dot(f)});
  }
  distance = std::max(d, 1e-5f);
  sceneRadius = std::max(sceneRadius, radius);
}

void OrbitCamera::setPreset(ViewPreset preset) {
  switch (preset) {
    case ViewPreset::Iso:
      yaw = 0.6f, pitch = 0.45f;
      break;
    case ViewPreset::Front:
      yaw = 0, pitch = 0;
      break;
    case ViewPreset::Back:
      yaw = kPi, pitch = 0;
      break;
    case ViewPreset::Left:
      yaw = -kPi / 2, pitch = 0;
      break;
    case ViewPreset::Right:
      yaw = kPi / 2, pitch = 0;
      break;
    case ViewPreset::Top:
      yaw = 0, pitch = 1.55f;
      break;
    case ViewPreset::Bottom:
      yaw = 0, pitch = -1.55f;
      break;
  }
}

bool OrbitCamera::project(const Eigen::Vector3f& p, float width, float height, Eigen::Vector2f& pixel) const {
  const Eigen::Vector4f clip = projection(width / std::max(height, 1.0f)) * view() * p.homogeneous();
  if (clip.w() <= 1e-9f) return false;
  const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
  pixel = Eigen::Vector2f((ndc.x() * 0.5f + 0.5f) * width, (0.5f - ndc.y() * 0.5f) * height);
  return true;
}

std::optional<Eigen::Vector4f> OrbitCamera::screenBox(const Aabb& b, float width, float height) const {
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (int c = 0; c < 8 && !b.empty(); ++c) {
    const Eigen::Vector3f corner(float(c & 1 ? b.hi.x() : b.lo.x()), float(c & 2 ? b.hi.y() : b.lo.y()),
                                 float(c & 4 ? b.hi.z() : b.lo.z()));
    Eigen::Vector2f px;
    if (!project(corner, width, height, px)) continue;
    x0 = std::min(x0, px.x()), y0 = std::min(y0, px.y()), x1 = std::max(x1, px.x()), y1 = std::max(y1, px.y());
  }
  if (!(x1 >= x0)) return std::nullopt;
  return Eigen::Vector4f(x0, y0, x1, y1);
}

}  // namespace dismantle::ui
