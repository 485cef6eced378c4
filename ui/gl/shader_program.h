#pragma once
// Compiling and linking GLSL programs from the embedded sources (shaders/*.glsl). A compile or
// link failure throws dismantle::Error with the driver's log, naming the shader.
#include <Eigen/Core>
#include <string>

#include "ui/gl/gl_object.h"

namespace dismantle::ui {

class ShaderProgram {
 public:
  ShaderProgram() = default;
  ShaderProgram(const std::string& name, const char* vertexSource, const char* fragmentSource);

  void use() const { glUseProgram(program_.id()); }
  GLint uniform(const char* name) const { return glGetUniformLocation(program_.id(), name); }
  void set(const char* name, const Eigen::Matrix4f& m) const;
  void set(const char* name, const Eigen::Vector3f& v) const;
  void set(const char* name, const Eigen::Vector4f& v) const;
  void set(const char* name, float v) const;
  void set(const char* name, int v) const;
  GLuint id() const { return program_.id(); }

 private:
  GlProgram program_;
};

}  // namespace dismantle::ui
