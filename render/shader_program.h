// A linked GLSL program and its uniforms. Needs a current context with GL loaded (gl_loader.h)
// for its whole life, like every GL object here; construction throws std::runtime_error with
// the compiler's log when a shader does not compile or link.
#pragma once

#include <Eigen/Core>
#include <string>
#include <unordered_map>

namespace sg {

class ShaderProgram {
 public:
  ShaderProgram(const char* vertex_source, const char* fragment_source, std::string name);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  // Set uniforms of this program; it must be in use. Unknown names are ignored (GL's rule for
  // uniforms the compiler optimised away).
  void set(const char* uniform, const Eigen::Matrix4f& m) const;
  void set(const char* uniform, const Eigen::Matrix3f& m) const;
  void set(const char* uniform, const Eigen::Vector3f& v) const;
  void set(const char* uniform, const Eigen::Vector4f& v) const;
  void set(const char* uniform, float x) const;
  // A sampler uniform reads texture unit `unit`.
  void set_sampler(const char* uniform, int unit) const;

 private:
  int location(const char* uniform) const;

  unsigned id_ = 0;
  std::string name_;
  mutable std::unordered_map<std::string, int> locations_;
};

}  // namespace sg
