#include "ui/render/render_target.h"

#include <algorithm>

#include "engine/core/error.h"

namespace dismantle::ui {
namespace {

void checkComplete(GLuint fbo, const char* what) {
  const GLenum status = glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) throw Error(std::string("framebuffer for ") + what + " is incomplete");
}

}  // namespace

Image readFramebuffer(GLuint framebuffer, int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> bottomUp(image.rgba.size());
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::copy_n(&bottomUp[(height - 1 - y) * row], row, &image.rgba[y * row]);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;  // screenshots are opaque
  return image;
}

void RenderTarget::resize(int width, int height, int samples) {
  width = std::max(width, 1);
  height = std::max(height, 1);
  if (width == width_ && height == height_ && samples == samples_) return;
  width_ = width;
  height_ = height;
  samples_ = samples;
  colorTexture_ = GlTexture::create();
  glTextureStorage2D(colorTexture_.id(), 1, GL_RGBA8, width, height);
  glTextureParameteri(colorTexture_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(colorTexture_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  resolvedFbo_ = GlFramebuffer::create();
  glNamedFramebufferTexture(resolvedFbo_.id(), GL_COLOR_ATTACHMENT0, colorTexture_.id(), 0);
  msaaFbo_.reset();
  msaaColor_.reset();
  msaaDepth_.reset();
  resolvedDepth_.reset();
  if (samples > 0) {
    msaaColor_ = GlRenderbuffer::create();
    glNamedRenderbufferStorageMultisample(msaaColor_.id(), samples, GL_RGBA8, width, height);
    msaaDepth_ = GlRenderbuffer::create();
    // Depth with stencil: the x-ray pass marks where its parts are in front (scene_renderer.h).
    glNamedRenderbufferStorageMultisample(msaaDepth_.id(), samples, GL_DEPTH24_STENCIL8, width, height);
    msaaFbo_ = GlFramebuffer::create();
    glNamedFramebufferRenderbuffer(msaaFbo_.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaaColor_.id());
    glNamedFramebufferRenderbuffer(msaaFbo_.id(), GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, msaaDepth_.id());
    checkComplete(msaaFbo_.id(), "the multisampled 3D view");
  } else {
    resolvedDepth_ = GlRenderbuffer::create();
    glNamedRenderbufferStorage(resolvedDepth_.id(), GL_DEPTH24_STENCIL8, width, height);
    glNamedFramebufferRenderbuffer(resolvedFbo_.id(), GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, resolvedDepth_.id());
  }
  checkComplete(resolvedFbo_.id(), "the 3D view");
}

void RenderTarget::bind() const {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, drawFramebuffer());
  glViewport(0, 0, width_, height_);
}

void RenderTarget::copyFrom(const RenderTarget& other) const {
  if (other.width_ != width_ || other.height_ != height_ || other.samples_ != samples_)
    throw Error("RenderTarget::copyFrom needs targets of the same size and samples");
  glDisable(GL_SCISSOR_TEST);
  glBlitNamedFramebuffer(other.drawFramebuffer(), drawFramebuffer(), 0, 0, width_, height_, 0, 0, width_, height_,
                         GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
}

void RenderTarget::resolve() const {
  if (!msaaFbo_) return;
  glBlitNamedFramebuffer(msaaFbo_.id(), resolvedFbo_.id(), 0, 0, width_, height_, 0, 0, width_, height_,
                         GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void PickTarget::resize(int width, int height) {
  width = std::max(width, 1);
  height = std::max(height, 1);
  if (width == width_ && height == height_) return;
  width_ = width;
  height_ = height;
  ids_ = GlTexture::create();
  glTextureStorage2D(ids_.id(), 1, GL_R32UI, width, height);
  depth_ = GlRenderbuffer::create();
  glNamedRenderbufferStorage(depth_.id(), GL_DEPTH_COMPONENT24, width, height);
  fbo_ = GlFramebuffer::create();
  glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0, ids_.id(), 0);
  glNamedFramebufferRenderbuffer(fbo_.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
  checkComplete(fbo_.id(), "picking");
}

void PickTarget::bind() const {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, width_, height_);
}

std::optional<std::uint32_t> PickTarget::read(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return std::nullopt;
  std::uint32_t id = 0;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, height_ - 1 - y, 1, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, &id);
  if (id == 0) return std::nullopt;
  return id;
}

}  // namespace dismantle::ui
