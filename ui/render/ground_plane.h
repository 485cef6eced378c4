#pragma once
// A subtle ground grid under the model (issue 5): it gives the view a floor, so up, down and the
// size of the assembly read at a glance. It lies a little under the model's box along the view's
// up axis, fades out with the distance from the model, is drawn after the opaque parts without
// writing depth (it never hides a part) and is not in the ID buffer (clicks go through it).
#include <Eigen/Core>

#include "engine/geometry/types.h"
#include "ui/gl/gl_object.h"
#include "ui/gl/shader_program.h"

namespace dismantle::ui {

struct GroundPlane {
  bool shown = false;
  bool zUp = false;                                  // the plane is z = height (else y = height)
  float height = 0;                                  // along the up axis
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  // on the plane, under the model's centre
  float radius = 1;                                  // faded out completely here
  float cell = 0.1f;                                 // grid spacing; every 10th line is brighter

  bool operator==(const GroundPlane&) const = default;
};

// The plane under `box` (world coordinates) for the given up axis: its height a small gap under
// the box (no z-fighting with a base plate's bottom face), its cell a round number (1, 2 or 5
// times a power of ten) giving roughly 10 to 40 cells across the model.
GroundPlane groundUnder(const Aabb& box, bool zUp);

class GroundRenderer {
 public:
  GroundRenderer();  // compiles its shaders; needs a current GL 4.5 context

  // Blends the plane into the bound framebuffer with the depth test on and depth writes off.
  // Nothing is drawn when the eye is under the plane: seen from below it would veil the model.
  void draw(const GroundPlane& plane, const Eigen::Matrix4f& viewProj, const Eigen::Vector3f& eye) const;

 private:
  ShaderProgram program_;
  GlVertexArray vao_;
};

}  // namespace dismantle::ui
