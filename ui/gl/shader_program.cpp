#include "ui/gl/shader_program.h"

#include <vector>

#include "engine/core/error.h"

namespace dismantle::ui {
namespace {

// Shaders are stored without a #version line so they can share one preamble.
constexpr const char* kPreamble = "#version 450 core\n";

GlShader compile(const std::string& name, GLenum stage, const char* source) {
  GlShader shader(glCreateShader(stage));
  const char* sources[] = {kPreamble, source};
  glShaderSource(shader.id(), 2, sources, nullptr);
  glCompileShader(shader.id());
  GLint ok = 0;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    glGetShaderInfoLog(shader.id(), length, nullptr, log.data());
    throw Error("shader " + name + (stage == GL_VERTEX_SHADER ? " (vertex)" : " (fragment)") +
                " does not compile: " + log.data());
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& name, const char* vertexSource, const char* fragmentSource) {
  GlShader vs = compile(name, GL_VERTEX_SHADER, vertexSource);
  GlShader fs = compile(name, GL_FRAGMENT_SHADER, fragmentSource);
  program_ = GlProgram::create();
  glAttachShader(program_.id(), vs.id());
  glAttachShader(program_.id(), fs.id());
  glLinkProgram(program_.id());
  glDetachShader(program_.id(), vs.id());
  glDetachShader(program_.id(), fs.id());
  GLint ok = 0;
  glGetProgramiv(program_.id(), GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(program_.id(), GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    glGetProgramInfoLog(program_.id(), length, nullptr, log.data());
    throw Error("shader program " + name + " does not link: " + log.data());
  }
}

void ShaderProgram::set(const char* name, const Eigen::Matrix4f& m) const {
  glProgramUniformMatrix4fv(program_.id(), uniform(name), 1, GL_FALSE, m.data());
}
void ShaderProgram::set(const char* name, const Eigen::Vector3f& v) const {
  glProgramUniform3fv(program_.id(), uniform(name), 1, v.data());
}
void ShaderProgram::set(const char* name, const Eigen::Vector4f& v) const {
  glProgramUniform4fv(program_.id(), uniform(name), 1, v.data());
}
void ShaderProgram::set(const char* name, float v) const { glProgramUniform1f(program_.id(), uniform(name), v); }
void ShaderProgram::set(const char* name, int v) const { glProgramUniform1i(program_.id(), uniform(name), v); }

}  // namespace dismantle::ui
