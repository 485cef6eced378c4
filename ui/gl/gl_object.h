#pragma once
// Move-only RAII owners for OpenGL names (ARCHITECTURE.md practice 3). Every GL object the UI
// creates lives in one of these, so a panel or renderer that goes away never leaks GPU memory
// and never deletes a name twice. Destructors never throw; they need the owning context current.
#include <glad/gl.h>

#include <utility>

namespace dismantle::ui {

template <class Traits>
class GlObject {
 public:
  GlObject() = default;
  static GlObject create() { return GlObject(Traits::create()); }
  explicit GlObject(GLuint id) : id_(id) {}
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  GlObject(GlObject&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  GlObject& operator=(GlObject&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  ~GlObject() { reset(); }

  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() noexcept {
    if (id_ != 0) Traits::destroy(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

struct BufferTraits {
  static GLuint create();
  static void destroy(GLuint id) noexcept;
};
struct VertexArrayTraits {
  static GLuint create();
  static void destroy(GLuint id) noexcept;
};
struct Texture2DTraits {
  static GLuint create();
  static void destroy(GLuint id) noexcept;
};
struct RenderbufferTraits {
  static GLuint create();
  static void destroy(GLuint id) noexcept;
};
struct FramebufferTraits {
  static GLuint create();
  static void destroy(GLuint id) noexcept;
};
struct ShaderTraits {  // created with a stage, see compileShader
  static GLuint create() { return 0; }
  static void destroy(GLuint id) noexcept;
};
struct ProgramTraits {
  static GLuint create();
  static void destroy(GLuint id) noexcept;
};
struct AnySamplesQueryTraits {  // occlusion query (GL_ANY_SAMPLES_PASSED)
  static GLuint create();
  static void destroy(GLuint id) noexcept;
};

using GlBuffer = GlObject<BufferTraits>;
using GlVertexArray = GlObject<VertexArrayTraits>;
using GlTexture = GlObject<Texture2DTraits>;
using GlRenderbuffer = GlObject<RenderbufferTraits>;
using GlFramebuffer = GlObject<FramebufferTraits>;
using GlShader = GlObject<ShaderTraits>;
using GlProgram = GlObject<ProgramTraits>;
using GlQuery = GlObject<AnySamplesQueryTraits>;

}  // namespace dismantle::ui
