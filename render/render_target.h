// The framebuffer the renderer draws a frame into before copying it to whatever framebuffer
// was bound (a window's, the offscreen context's): multisampled when the driver allows (4x on
// llvmpipe), with depth and stencil (the shadow pass counts overlaps in the stencil) that the
// destination need not have. Needs a current context with GL loaded for its whole life.
#pragma once

namespace sg {

class RenderTarget {
 public:
  // samples: wanted MSAA samples, clamped to GL_MAX_SAMPLES; 0 = no multisampling.
  explicit RenderTarget(int samples = 4);
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  // (Re)allocates for this size when it changed, and binds the target for drawing. Throws
  // std::runtime_error when the driver reports the framebuffer incomplete.
  void bind(int width, int height);
  // Copies the frame (resolving the samples) into framebuffer `destination`, same size, and
  // leaves `destination` bound.
  void resolve_into(unsigned destination) const;
  int samples() const { return samples_; }

 private:
  void allocate();
  void release();

  unsigned framebuffer_ = 0, color_ = 0, depth_stencil_ = 0;
  int width_ = 0, height_ = 0, samples_ = 0;
};

}  // namespace sg
