// The 3D viewport's picture: a colour texture and a depth buffer behind a framebuffer that
// RobotRenderer draws into (directly without multisampling; else it resolves its own
// multisampled frame into it), shown in the UI with ImGui::Image. Needs the app's context current
// for its whole life.
#pragma once

#include <cstdint>

namespace sg {

class ViewportTexture {
 public:
  ViewportTexture() = default;
  ~ViewportTexture();
  ViewportTexture(const ViewportTexture&) = delete;
  ViewportTexture& operator=(const ViewportTexture&) = delete;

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
