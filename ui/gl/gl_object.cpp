#include "ui/gl/gl_object.h"

namespace dismantle::ui {

// GL 4.5 direct state access: objects exist (and may be configured) as soon as they are created.
GLuint BufferTraits::create() {
  GLuint id = 0;
  glCreateBuffers(1, &id);
  return id;
}
void BufferTraits::destroy(GLuint id) noexcept { glDeleteBuffers(1, &id); }

GLuint VertexArrayTraits::create() {
  GLuint id = 0;
  glCreateVertexArrays(1, &id);
  return id;
}
void VertexArrayTraits::destroy(GLuint id) noexcept { glDeleteVertexArrays(1, &id); }

GLuint Texture2DTraits::create() {
  GLuint id = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &id);
  return id;
}
void Texture2DTraits::destroy(GLuint id) noexcept { glDeleteTextures(1, &id); }

GLuint RenderbufferTraits::create() {
  GLuint id = 0;
  glCreateRenderbuffers(1, &id);
  return id;
}
void RenderbufferTraits::destroy(GLuint id) noexcept { glDeleteRenderbuffers(1, &id); }

GLuint FramebufferTraits::create() {
  GLuint id = 0;
  glCreateFramebuffers(1, &id);
  return id;
}
void FramebufferTraits::destroy(GLuint id) noexcept { glDeleteFramebuffers(1, &id); }

GLuint AnySamplesQueryTraits::create() {
  GLuint id = 0;
  glCreateQueries(GL_ANY_SAMPLES_PASSED, 1, &id);
  return id;
}
void AnySamplesQueryTraits::destroy(GLuint id) noexcept { glDeleteQueries(1, &id); }

void ShaderTraits::destroy(GLuint id) noexcept { glDeleteShader(id); }

GLuint ProgramTraits::create() { return glCreateProgram(); }
void ProgramTraits::destroy(GLuint id) noexcept { glDeleteProgram(id); }

}  // namespace dismantle::ui
