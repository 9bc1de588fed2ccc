#include "render/shader_program.h"

#include <glad/gl.h>

#include <stdexcept>
#include <vector>

namespace sg {

namespace {

GLuint compile(GLenum kind, const char* source, const std::string& name) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(std::max(length, 1)));
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw std::runtime_error(name + (kind == GL_VERTEX_SHADER ? " vertex" : " fragment") +
                             " shader: " + log.data());
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const char* vertex_source, const char* fragment_source,
                             std::string name)
    : name_(std::move(name)) {
  const GLuint vertex = compile(GL_VERTEX_SHADER, vertex_source, name_);
  GLuint fragment = 0;
  try {
    fragment = compile(GL_FRAGMENT_SHADER, fragment_source, name_);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vertex);
  glAttachShader(id_, fragment);
  glLinkProgram(id_);
  glDeleteShader(vertex);  // flagged; freed with the program
  glDeleteShader(fragment);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(std::max(length, 1)));
    glGetProgramInfoLog(id_, length, nullptr, log.data());
    glDeleteProgram(id_);
    throw std::runtime_error(name_ + " program: " + log.data());
  }
}

ShaderProgram::~ShaderProgram() {
  glDeleteProgram(id_);
}

void ShaderProgram::use() const {
  glUseProgram(id_);
}

int ShaderProgram::location(const char* uniform) const {
  auto it = locations_.find(uniform);
  if (it == locations_.end())
    it = locations_.emplace(uniform, glGetUniformLocation(id_, uniform)).first;
  return it->second;
}

// Eigen stores column-major by default, which is what GL expects (transpose = GL_FALSE).
void ShaderProgram::set(const char* uniform, const Eigen::Matrix4f& m) const {
  glUniformMatrix4fv(location(uniform), 1, GL_FALSE, m.data());
}

void ShaderProgram::set(const char* uniform, const Eigen::Matrix3f& m) const {
  glUniformMatrix3fv(location(uniform), 1, GL_FALSE, m.data());
}

void ShaderProgram::set(const char* uniform, const Eigen::Vector3f& v) const {
  glUniform3fv(location(uniform), 1, v.data());
}

void ShaderProgram::set(const char* uniform, const Eigen::Vector4f& v) const {
  glUniform4fv(location(uniform), 1, v.data());
}

void ShaderProgram::set(const char* uniform, float x) const {
  glUniform1f(location(uniform), x);
}

void ShaderProgram::set_sampler(const char* uniform, int unit) const {
  glUniform1i(location(uniform), unit);
}

}  // namespace sg
