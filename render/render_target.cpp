#include "render/render_target.h"

#include <glad/gl.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sg {

RenderTarget::RenderTarget(int samples) {
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(samples, 0, static_cast<int>(max_samples));
}

RenderTarget::~RenderTarget() {
  release();
}

void RenderTarget::release() {
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (color_) glDeleteRenderbuffers(1, &color_);
  if (depth_stencil_) glDeleteRenderbuffers(1, &depth_stencil_);
  framebuffer_ = color_ = depth_stencil_ = 0;
}

void RenderTarget::allocate() {
  release();
  glGenFramebuffers(1, &framebuffer_);
  glGenRenderbuffers(1, &color_);
  glGenRenderbuffers(1, &depth_stencil_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width_, height_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_stencil_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH24_STENCIL8, width_, height_);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            depth_stencil_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    std::ostringstream message;
    message << "render target " << width_ << "x" << height_ << " with " << samples_
            << " samples is incomplete (status 0x" << std::hex << status << ")";
    throw std::runtime_error(message.str());
  }
}

void RenderTarget::bind(int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("render target: empty size");
  if (width != width_ || height != height_ || !framebuffer_) {
    width_ = width;
    height_ = height;
    allocate();
  }
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
}

void RenderTarget::resolve_into(unsigned destination) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, destination);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, destination);
}

}  // namespace sg
