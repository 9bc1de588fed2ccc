#include "render/shadow_map.h"

#include <glad/gl.h>

#include <cmath>
#include <stdexcept>

#include "render/camera.h"

namespace sg {

Eigen::Matrix4d sun_view_projection(const Eigen::Vector3d& to_sun, const Eigen::Vector3d& center,
                                    double radius) {
  const Eigen::Vector3d l = to_sun.normalized();
  const Eigen::Vector3d up =
      std::abs(l.z()) < 0.99 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const double back = 2 * radius;  // the eye sits this far sunwards of the centre
  const Eigen::Matrix4d view = look_at(center + back * l, center, up);
  // Orthographic: x, y in [-radius, radius]; depth from the eye to 20 radii beyond the centre.
  const double near = 0, far = back + 20 * radius;
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  ortho(0, 0) = 1 / radius;
  ortho(1, 1) = 1 / radius;
  ortho(2, 2) = -2 / (far - near);
  ortho(2, 3) = -(far + near) / (far - near);
  return ortho * view;
}

ShadowMap::ShadowMap(int size) : size_(size) {
  glGenTextures(1, &depth_texture_);
  glBindTexture(GL_TEXTURE_2D, depth_texture_);
  // 32-bit float depth: llvmpipe compares it without unpacking, which made the shadowed frame
  // about a quarter cheaper than 24-bit normalised depth (docs/rendering.md), at no less
  // precision (the sun's projection is orthographic, so depth is linear in [0, 1]).
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, size, size, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
               nullptr);
  // Linear filtering of a comparison gives 2x2 percentage-closer filtering for free.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_texture_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(1, &depth_texture_);
    throw std::runtime_error("shadow map framebuffer incomplete");
  }
}

ShadowMap::~ShadowMap() {
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteTextures(1, &depth_texture_);
}

void ShadowMap::begin_casters() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, size_, size_);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
}

void ShadowMap::bind_texture(int unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D, depth_texture_);
}

}  // namespace sg
