// The platform of `sensegraph gui --headless`: an offscreen OSMesa context of a fixed size, no
// mouse, and a fixed time step, so that a script gives the same frames on every run. Keys come
// only from the script's `key` action, through the io.KeyMap set up here, and the pointer only
// from its `mouse` action (written over this platform's "no pointer", mouse_gesture.h).
#pragma once

#include "app/gui/platform.h"
#include "render/osmesa_context.h"

namespace sg {

class HeadlessPlatform final : public Platform {
 public:
  // Throws std::runtime_error when no offscreen context can be made.
  HeadlessPlatform(int width, int height);

  GlContext& context() override { return context_; }
  bool headless() const override { return true; }
  void init_imgui() override;
  void shutdown_imgui() override {}
  void poll_events() override {}
  void new_frame() override;
  void present() override;
  bool close_requested() const override { return false; }
  void cancel_close() override {}
  std::vector<std::string> take_dropped_files() override { return {}; }
  void set_title(const std::string&) override {}
  int letter_key(char upper_case_letter) const override { return upper_case_letter; }

  static constexpr double kFrameTime = 1.0 / 60.0;  // s: what each headless frame advances
  // io.KeysDown index of ImGui's named key k (Space, Delete, ...) is kNamedKeyBase + k: above
  // the ASCII letters, which keep their upper-case code (letter_key, as in GLFW).
  static constexpr int kNamedKeyBase = 256;

 private:
  OsMesaContext context_;
};

}  // namespace sg
