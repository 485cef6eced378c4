#pragma once
// Offscreen framebuffers. The 3D view always renders into a RenderTarget (multisampled colour +
// depth, resolved into a texture) so the windowed and headless paths are the same and the view
// can be saved or shown as an ImGui image. PickTarget is the ID buffer for picking by click (§4.2.2).
#include <cstdint>
#include <optional>
#include <vector>

#include "ui/gl/gl_object.h"

namespace dismantle::ui {

// Rows top-down, 4 bytes per pixel (RGBA8).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
  const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

// Reads the currently bound read framebuffer (0 = window back buffer) into a top-down image.
Image readFramebuffer(GLuint framebuffer, int width, int height);

class RenderTarget {
 public:
  // samples = 0 renders directly into the resolved texture (no MSAA).
  void resize(int width, int height, int samples);
  void bind() const;     // draw framebuffer + viewport
  void resolve() const;  // MSAA → texture (no-op without MSAA)
  // Colour and depth of `other` (same size and samples) into this target's draw framebuffer:
  // the motion blur starts every frame from the parts that stay, drawn once.
  void copyFrom(const RenderTarget& other) const;
  GLuint colorTexture() const { return colorTexture_.id(); }
  GLuint resolvedFramebuffer() const { return resolvedFbo_.id(); }
  Image read() const { return readFramebuffer(resolvedFbo_.id(), width_, height_); }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  GLuint drawFramebuffer() const { return msaaFbo_ ? msaaFbo_.id() : resolvedFbo_.id(); }
  int width_ = 0, height_ = 0, samples_ = -1;
  GlFramebuffer msaaFbo_, resolvedFbo_;
  GlRenderbuffer msaaColor_, msaaDepth_, resolvedDepth_;
  GlTexture colorTexture_;
};

// Integer ID buffer: each part is drawn with id = part index + 1; 0 is background.
class PickTarget {
 public:
  void resize(int width, int height);
  void bind() const;
  // The id under pixel (x, y) (top-down window convention), if any.
  std::optional<std::uint32_t> read(int x, int y) const;

 private:
  int width_ = 0, height_ = 0;
  GlFramebuffer fbo_;
  GlTexture ids_;
  GlRenderbuffer depth_;
};

}  // namespace dismantle::ui
