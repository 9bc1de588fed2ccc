// The desktop app's platform adapter (STYLE.md, after MuJoCo simulate): what the UI needs from
// a window system, behind one small interface, so the same UI code runs in a GLFW window and
// headless through OSMesa. A platform owns the GL context (render/gl_context.h), feeds Dear
// ImGui its display size, time step and input, and shows the finished frame.
#pragma once

#include <string>
#include <vector>

#include "render/gl_context.h"

namespace sg {

class Platform {
 public:
  virtual ~Platform() = default;

  virtual GlContext& context() = 0;
  virtual bool headless() const = 0;

  // After ImGui::CreateContext: installs the platform half of the ImGui backend (input
  // callbacks). shutdown_imgui() before ImGui::DestroyContext.
  virtual void init_imgui() = 0;
  virtual void shutdown_imgui() = 0;

  // Handles window-system events (input, resize, close, dropped files).
  virtual void poll_events() = 0;
  // The platform half of ImGui's new frame: io.DisplaySize, io.DeltaTime, mouse and keys.
  virtual void new_frame() = 0;
  // Shows the frame that was just drawn into the default framebuffer.
  virtual void present() = 0;

  // The user asked to close the window (headless: never); cancel_close() keeps it open (for
  // an "unsaved changes" question).
  virtual bool close_requested() const = 0;
  virtual void cancel_close() = 0;

  // Paths dropped on the window since the last call, in drop order.
  virtual std::vector<std::string> take_dropped_files() = 0;
  virtual void set_title(const std::string& title) = 0;

  // The io.KeysDown index of a letter key (ImGui 1.86 names only a few letters itself).
  virtual int letter_key(char upper_case_letter) const = 0;
};

}  // namespace sg
