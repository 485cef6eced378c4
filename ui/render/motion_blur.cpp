#include "ui/render/motion_blur.h"

#include <dismantle_shaders/shaders.h>

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"

namespace dismantle::ui {
namespace {

// The blend factor a_i that folds frame i into the normalised accumulation m:
// m_i = (1 − a_i)·m_(i−1) + a_i·frame_i with a_i = (1 − P)/(1 − P^(i+1)). Unfolding it gives the
// weights of motionBlurWeights; a_0 = 1 loads the first frame (glAccum(GL_LOAD)).
double blendFactor(int i, double p) {
  if (p >= 1.0) return 1.0 / (i + 1);
  return (1.0 - p) / (1.0 - std::pow(p, i + 1));
}

}  // namespace

std::vector<double> motionBlurWeights(const MotionBlurParams& params) {
  const int n = std::max(params.frames, 0);
  const double p = std::clamp(double(params.persistence), 0.0, 1.0);
  std::vector<double> w(std::size_t(n) + 1, 0.0);
  // Fold the frames exactly as render() does, tracking each frame's share.
  for (int i = 0; i <= n; ++i) {
    const double a = blendFactor(i, p);
    for (int k = 0; k < i; ++k) w[std::size_t(k)] *= 1.0 - a;
    w[std::size_t(i)] = a;
  }
  return w;
}

MotionBlur::MotionBlur()
    : program_("blur-accumulate", shaders::background_vs_glsl, shaders::blur_accumulate_fs_glsl),
      vao_(GlVertexArray::create()) {}

void MotionBlur::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  width_ = width, height_ = height;
  accumulation_ = GlTexture::create();
  glTextureStorage2D(accumulation_.id(), 1, GL_RGBA16F, width, height);
  fbo_ = GlFramebuffer::create();
  glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0, accumulation_.id(), 0);
  if (glCheckNamedFramebufferStatus(fbo_.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("framebuffer for the motion blur's accumulation is incomplete");
}

void MotionBlur::render(const MotionBlurParams& params, RenderTarget& view,
                        const std::function<void(float travel)>& drawFrame) {
  resize(view.width(), view.height());
  const int n = std::clamp(params.frames, 1, MotionBlurParams::kMaxFrames);
  const double p = std::clamp(double(params.persistence), 0.0, 1.0);
  auto fullScreen = [&](GLuint drawFbo, GLuint texture) {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, drawFbo);
    glViewport(0, 0, width_, height_);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    program_.use();
    program_.set("uFrame", 0);
    glBindTextureUnit(0, texture);
    glBindVertexArray(vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
  };
  for (int i = 0; i <= n; ++i) {
    drawFrame(float(i) / float(n));
    // acc = acc·(1 − a) + frame·a: the constant alpha carries a (glAccum's MULT and ACCUM in one).
    // Frame 0 is copied, not blended: the fresh texture's contents are undefined (0·NaN is NaN).
    if (i > 0) glEnable(GL_BLEND);
    glBlendColor(0, 0, 0, float(blendFactor(i, p)));
    glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
    fullScreen(fbo_.id(), view.colorTexture());
    glDisable(GL_BLEND);
  }
  fullScreen(view.resolvedFramebuffer(), accumulation_.id());  // glAccum(GL_RETURN)
  glBindTextureUnit(0, 0);
  glBindVertexArray(0);
}

}  // namespace dismantle::ui
