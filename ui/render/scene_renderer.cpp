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
  program.set("uTravel", 1.0f);  // displacements shown whole (the blur's frames scale them)
  program.set("uSection", section_);
}

void SceneRenderer::clearWithBackground() {
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  drawBackground();
}

void SceneRenderer::drawBackground() {
  glDisable(GL_DEPTH_TEST);
  backgroundProgram_.use();
  backgroundProgram_.set("uTop", look_.backgroundTop);
  backgroundProgram_.set("uBottom", look_.backgroundBottom);
  glBindVertexArray(emptyVao_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
}

void SceneRenderer::drawPasses(const OrbitCamera& camera, float aspect, bool overlays) {
  drawBackground();
  partProgram_.use();
  setCommonUniforms(partProgram_, camera, aspect);
  if (parts_) parts_->drawOpaque();
  groundRenderer_.draw(ground_, Eigen::Matrix4f(camera.projection(aspect) * camera.view()), camera.eye());
  if (overlays) {
    overlayProgram_.use();
    setCommonUniforms(overlayProgram_, camera, aspect);
    overlay_.draw();
  }
  partProgram_.use();
  drawTransparentParts();
  glBindVertexArray(0);
}

bool SceneRenderer::anySamplePasses(const std::vector<int>& parts, const OrbitCamera& camera, float aspect) {
  if (!parts_ || parts.empty()) return false;
  if (!occlusionQuery_) occlusionQuery_ = GlQuery::create();
  // Depth test only: nothing is written, so the tests of several partitions do not see each other.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  partProgram_.use();
  setCommonUniforms(partProgram_, camera, aspect);
  glBeginQuery(GL_ANY_SAMPLES_PASSED, occlusionQuery_.id());
  parts_->drawParts(parts);
  glEndQuery(GL_ANY_SAMPLES_PASSED);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glBindVertexArray(0);
  GLuint passed = 0;
  glGetQueryObjectuiv(occlusionQuery_.id(), GL_QUERY_RESULT, &passed);  // waits: the cue is for this frame
  return passed != 0;
}

void SceneRenderer::drawXray() {
  if (!parts_ || parts_->xrayParts().empty()) return;
  if (!occlusionQuery_) occlusionQuery_ = GlQuery::create();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  std::vector<int> xray;  // the ones no sample of which is in front
  for (int p : parts_->xrayParts()) {
    glBeginQuery(GL_ANY_SAMPLES_PASSED, occlusionQuery_.id());
    parts_->drawParts({p});
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    GLuint passed = 0;
    glGetQueryObjectuiv(occlusionQuery_.id(), GL_QUERY_RESULT, &passed);  // waits: few parts, this frame
    if (!passed) xray.push_back(p);
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  if (xray.empty()) return;
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0xFF);
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDepthFunc(GL_LEQUAL);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  parts_->drawParts(xray);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthFunc(GL_GREATER);
  glStencilFunc(GL_EQUAL, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  partProgram_.set("uXray", 1);
  parts_->drawParts(xray);
  partProgram_.set("uXray", 0);
  glDisable(GL_BLEND);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glDisable(GL_STENCIL_TEST);
  glBindVertexArray(0);
}

void SceneRenderer::drawTransparentParts() {
  if (!parts_ || !parts_->hasTransparent()) return;
  // Unsorted blending with depth writes off: faces of see-through parts never hide each other.
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  // Issue 21 (z-fighting): where a see-through part touches an opaque one, its contact face lies
  // in the plane of the opaque face but is triangulated differently, so the LEQUAL test against
  // the opaque depth passed at some pixels and not others, a pattern that changed with every
  // sub-pixel camera move. Pushing the see-through faces back by a few depth steps (scaled with
  // their slope, so grazing views hold too) makes the opaque face win every tie, as it should:
  // the contact face is the same surface, seen once through the see-through part. The offset is
  // far below any real gap between faces, and the opaque pass is not offset, so it is unchanged.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 4.0f);
  parts_->drawTransparent();
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

bool SceneRenderer::render(const OrbitCamera& camera, int width, int height) {
  const float aspect = float(width) / float(std::max(height, 1));
  Drawn now{camera.view(), camera.projection(aspect), width, height, look_, revision_};
  const bool cameraSame = now.view == last_.view && now.projection == last_.projection && now.width == last_.width &&
                          now.height == last_.height;
  const bool same = cameraSame && now.revision == last_.revision && now.look.backgroundTop == last_.look.backgroundTop &&
                    now.look.backgroundBottom == last_.look.backgroundBottom &&
                    now.look.highlight == last_.look.highlight && now.look.samples == last_.look.samples;
  if (same && !last_.blurDeferred) return false;
  const bool wantBlur = blur_.on() && parts_ && parts_->hasMoving();
  now.blurDeferred = wantBlur && blurOnlyAtRest_ && !cameraSame && drawn_ > 0;
  const bool blurred = wantBlur && !now.blurDeferred;
  lastBlurred_ = blurred;
  last_ = now;
  ++drawn_;
  target_.resize(width, height, look_.samples);
  // Without blur everything goes straight into target_; with it, what does not move goes into
  // staying_ once and every blur frame starts from a copy of it (equivalent to drawing it in
  // every frame: it is the same in each, and the copied depth hides displaced parts behind it).
  RenderTarget& first = blurred ? staying_ : target_;
  if (blurred) staying_.resize(width, height, look_.samples);
  first.bind();
  clearWithBackground();
  partProgram_.use();
  setCommonUniforms(partProgram_, camera, aspect);
  if (parts_) blurred ? parts_->drawOpaqueStaying() : parts_->drawOpaque();
  // After the opaque parts, whose depth hides it; before the see-through parts, which blend over
  // it. Under the blur the displaced parts come after it: they are above the ground (the
  // workbench places it under the explosion's bounds), where its depth test would hide it anyway.
  groundRenderer_.draw(ground_, Eigen::Matrix4f(camera.projection(aspect) * camera.view()), camera.eye());
  overlayProgram_.use();
  setCommonUniforms(overlayProgram_, camera, aspect);
  overlay_.draw();
  if (!blurred) {
    partProgram_.use();
    drawTransparentParts();
    drawXray();
    glBindVertexArray(0);
    if (extra_) extra_(*this, camera, width, height);  // sharp frames only: the animation view is never blurred
    target_.resolve();
    return true;
  }
  blurPass_.render(blur_, target_, [&](float travel) {
    target_.copyFrom(staying_);
    target_.bind();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    partProgram_.use();
    partProgram_.set("uTravel", travel);
    parts_->drawOpaqueMoving();
    drawTransparentParts();  // the see-through parts that stay too: they blend over what moves
    drawXray();  // as in a sharp frame, so the blur is the mean of sharp frames
    glBindVertexArray(0);
    target_.resolve();
  });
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
  idProgram_.set("uTravel", 1.0f);  // picks what is drawn where it ends, as the sharp preview
  idProgram_.set("uSection", section_);  // a click goes through what the section cut away
  parts_->drawAll();
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
  const auto id = pickTarget_.read(x, y);
  if (!id) return std::nullopt;
  return int(*id) - 1;
}

}  // namespace dismantle::ui
