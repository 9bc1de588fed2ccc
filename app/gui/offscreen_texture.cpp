#include "app/gui/offscreen_texture.h"

#include <glad/gl.h>

#include <stdexcept>

namespace sg {

OffscreenTexture::~OffscreenTexture() {
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (texture_) glDeleteTextures(1, &texture_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
}

void OffscreenTexture::bind(int width, int height) {
  if (width < 1 || height < 1) throw std::invalid_argument("viewport texture: empty size");
  if (!framebuffer_) {
    glGenFramebuffers(1, &framebuffer_);
    glGenTextures(1, &texture_);
    glGenRenderbuffers(1, &depth_);
  }
  if (width != width_ || height != height_) {
    width_ = width;
    height_ = height;
    // The same texture name is kept, so draw lists built this frame still point at it.
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    // Drawn one texel to a pixel (the panel sizes it in framebuffer pixels): nearest gives
    // the same picture as bilinear, at a fraction of the cost on llvmpipe.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    // A depth buffer, so that RobotRenderer draws a frame without multisampling straight into
    // the texture instead of copying it from a target of its own.
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("viewport framebuffer incomplete");
  }
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
}

void OffscreenTexture::unbind() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace sg
