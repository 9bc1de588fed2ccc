// The platform of the desktop window: GLFW (Debian libglfw3) with an OpenGL 3.3 core context,
// Dear ImGui's GLFW backend for input, files dropped on the window collected for the app. GL
// functions come through glfwGetProcAddress (render/gl_loader.h): the same executable also
// links OSMesa for headless mode, so nothing may call libGL directly.
#pragma once

#include <memory>

#include "app/gui/platform.h"

struct GLFWwindow;

namespace sg {

class GlfwPlatform final : public Platform {
 public:
  // Opens the window and makes its context current. Throws std::runtime_error when there is
  // no display or no 3.3 core context.
  GlfwPlatform(int width, int height, const std::string& title);
  ~GlfwPlatform() override;
  GlfwPlatform(const GlfwPlatform&) = delete;
  GlfwPlatform& operator=(const GlfwPlatform&) = delete;

  GlContext& context() override;
  bool headless() const override { return false; }
  void init_imgui() override;
  void shutdown_imgui() override;
  void poll_events() override;
  void new_frame() override;
  void present() override;
  bool close_requested() const override;
  void cancel_close() override;
  std::vector<std::string> take_dropped_files() override;
  void set_title(const std::string& title) override;
  int letter_key(char upper_case_letter) const override;

  // The window's size in screen coordinates (for the settings).
  void window_size(int& width, int& height) const;

 private:
  class Context;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<Context> context_;
  std::vector<std::string> dropped_;
  bool imgui_ready_ = false;
};

}  // namespace sg
