// A picture the UI draws offscreen and shows with ImGui::Image: a colour texture and a depth
// buffer behind a framebuffer. The 3D viewport's RobotRenderer draws into one (directly
// without multisampling; else it resolves its own multisampled frame into it), and so does the
// graph canvas's layer (canvas_layer.h). Sampled nearest: it is shown one texel to a pixel.
// Needs the app's context current for its whole life.
#pragma once

#include <cstdint>

namespace sg {

class OffscreenTexture {
 public:
  OffscreenTexture() = default;
  ~OffscreenTexture();
  OffscreenTexture(const OffscreenTexture&) = delete;
  OffscreenTexture& operator=(const OffscreenTexture&) = delete;

  // (Re)allocates for this size when it changed and binds the framebuffer for drawing.
  void bind(int width, int height);
  // Binds the window's (default) framebuffer again.
  static void unbind();
  // For ImGui::Image; 0 before the first bind().
  std::uintptr_t texture() const { return texture_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  unsigned framebuffer_ = 0, texture_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace sg
