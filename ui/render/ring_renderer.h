#pragma once
// Screen-space rings (the animation view's highlighting billboards, §4.2.5.4), drawn on top of
// whatever is in the framebuffer: depth test off, alpha blended.
#include <Eigen/Core>

#include "ui/gl/shader_program.h"

namespace dismantle::ui {

class RingRenderer {
 public:
  RingRenderer();  // compiles its shaders; needs a current GL 4.5 context

  // Centre and sizes in pixels of the bound viewport (x right, y up, origin bottom left), which is
  // `viewportWidth` × `viewportHeight` pixels at framebuffer position (0, 0).
  void draw(const Eigen::Vector2f& centre, float radius, float lineWidth, const Eigen::Vector4f& colour,
            int viewportWidth, int viewportHeight) const;

 private:
  ShaderProgram program_;
  GlVertexArray vao_;
};

}  // namespace dismantle::ui
