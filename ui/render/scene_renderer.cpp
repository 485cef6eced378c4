#include "ui/render/scene_renderer.h"

#include <dismantle_shaders/shaders.h>

namespace dismantle::ui {

SceneRenderer::SceneRenderer()
    : partProgram_("part", shaders::part_vs_glsl, shaders::part_fs_glsl),
      overlayProgram_("overlay", shaders::overlay_vs_glsl, shaders::part_fs_glsl),
      idProgram_("part-id", shaders::part_vs_glsl, shaders::part_id_fs_glsl),
      backgroundProgram_("background", shaders::background_vs_glsl, shaders::background_fs_glsl),
      emptyVao_(GlVertexArray::create()) {}

void SceneRenderer::setAssembly(const Assembly* assembly) {
  ++revision_;
  parts_.reset();
  if (assembly) parts_ = std::make_unique<AssemblyRenderer>(*assembly);
}

void SceneRenderer::setCommonUniforms(const ShaderProgram& program, const OrbitCamera& camera, float aspect) const {
  program.set("uViewProj", Eigen::Matrix4f(camera.projection(aspect) * camera.view()));
  program.set("uEye", camera.eye());
  // Lights follow the camera: key from the upper left, fill from the lower right.
  const Eigen::Vector3f back = -camera.forward(), right = camera.right(), up = camera.up();
  program.set("uKeyDir", Eigen::Vector3f((0.55f * back - 0.45f * right + 0.70f * up).normalized()));
  program.set("uFillDir", Eigen::Vector3f((0.50f * back + 0.70f * right - 0.30f * up).normalized()));
  program.set("uHighlight", look_.highlight);
}

bool SceneRenderer::render(const OrbitCamera& camera, int width, int height) {
  const float aspect0 = float(width) / float(std::max(height, 1));
  Drawn now{camera.view(), camera.projection(aspect0), width, height, look_, revision_};
  const bool same = now.view == last_.view && now.projection == last_.projection && now.width == last_.width &&
                    now.height == last_.height && now.revision == last_.revision &&
                    now.look.backgroundTop == last_.look.backgroundTop &&
                    now.look.backgroundBottom == last_.look.backgroundBottom &&
                    now.look.highlight == last_.look.highlight && now.look.samples == last_.look.samples;
  if (same) return false;
  last_ = now;
  ++drawn_;
  target_.resize(width, height, look_.samples);
  target_.bind();
  const float aspect = float(width) / float(std::max(height, 1));
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  backgroundProgram_.use();
  backgroundProgram_.set("uTop", look_.backgroundTop);
  backgroundProgram_.set("uBottom", look_.backgroundBottom);
  glBindVertexArray(emptyVao_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  if (parts_) {
    partProgram_.use();
    setCommonUniforms(partProgram_, camera, aspect);
    parts_->drawOpaque();
  }
  // After the opaque parts, whose depth hides it; before the see-through parts, which blend over it.
  groundRenderer_.draw(ground_, Eigen::Matrix4f(camera.projection(aspect) * camera.view()), camera.eye());
  overlayProgram_.use();
  setCommonUniforms(overlayProgram_, camera, aspect);
  overlay_.draw();
  if (parts_ && parts_->hasTransparent()) {
    // Unsorted blending with depth writes off: faces of see-through parts never hide each other.
    partProgram_.use();
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    parts_->drawTransparent();
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glBindVertexArray(0);
  target_.resolve();
  return true;
}

std::optional<int> SceneRenderer::pick(const OrbitCamera& camera, int width, int height, int x, int y) {
  if (!parts_) return std::nullopt;
  pickTarget_.resize(width, height);
  pickTarget_.bind();
  // Only the pixel under the cursor matters.
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, height - 1 - y, 1, 1);
  const GLuint zero[4] = {0, 0, 0, 0};
  glClearBufferuiv(GL_COLOR, 0, zero);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  idProgram_.use();
  idProgram_.set("uViewProj", Eigen::Matrix4f(camera.projection(float(width) / float(std::max(height, 1))) * camera.view()));
  parts_->drawAll();
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
  const auto id = pickTarget_.read(x, y);
  if (!id) return std::nullopt;
  return int(*id) - 1;
}

}  // namespace dismantle::ui
