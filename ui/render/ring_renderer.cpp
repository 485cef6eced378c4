#include "ui/render/ring_renderer.h"

#include <dismantle_shaders/shaders.h>

namespace dismantle::ui {

RingRenderer::RingRenderer()
    : program_("ring", shaders::ring_vs_glsl, shaders::ring_fs_glsl), vao_(GlVertexArray::create()) {}

void RingRenderer::draw(const Eigen::Vector2f& centre, float radius, float lineWidth, const Eigen::Vector4f& colour,
                        int viewportWidth, int viewportHeight) const {
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  program_.use();
  program_.set("uRing", Eigen::Vector4f(centre.x(), centre.y(), radius, lineWidth));
  program_.set("uViewport", Eigen::Vector4f(0, 0, float(viewportWidth), float(viewportHeight)));
  program_.set("uColour", colour);
  glBindVertexArray(vao_.id());
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
}

}  // namespace dismantle::ui
