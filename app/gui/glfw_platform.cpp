#include "app/gui/glfw_platform.h"

// glad before GLFW: GLFW then includes no GL header of its own.
#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "render/gl_loader.h"

namespace sg {

namespace {

GlProc glfw_proc_address(const char* name) {
  return glfwGetProcAddress(name);
}

std::string& last_glfw_error() {
  static std::string error;
  return error;
}

void on_glfw_error(int code, const char* description) {
  last_glfw_error() = "GLFW error " + std::to_string(code) + ": " + description;
}

void on_drop(GLFWwindow* window, int count, const char** paths) {
  auto* dropped = static_cast<std::vector<std::string>*>(glfwGetWindowUserPointer(window));
  for (int i = 0; i < count; ++i) dropped->emplace_back(paths[i]);
}

}  // namespace

// The window's default framebuffer as a GlContext.
class GlfwPlatform::Context final : public GlContext {
 public:
  explicit Context(GLFWwindow* window) : window_(window) {}
  void make_current() override {
    glfwMakeContextCurrent(window_);
    load_gl(proc_loader());
  }
  int width() const override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return w;
  }
  int height() const override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return h;
  }
  void resize(int width, int height) override { glfwSetWindowSize(window_, width, height); }
  // The back buffer: call after drawing a frame and before present() swaps it away.
  Image read_pixels() const override {
    const int w = width(), h = height();
    Image image(w, h);
    GLint previous_read = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous_read);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous_read));
    image.flip_rows();
    return image;
  }
  GlProcLoader proc_loader() const override { return &glfw_proc_address; }

 private:
  GLFWwindow* window_;
};

GlfwPlatform::GlfwPlatform(int width, int height, const std::string& title) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit())
    throw std::runtime_error("cannot open a window (" + last_glfw_error() +
                             "); is there a display? Use --headless without one");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    glfwTerminate();
    throw std::runtime_error("cannot create an OpenGL 3.3 core window (" + last_glfw_error() + ")");
  }
  glfwSetWindowUserPointer(window_, &dropped_);
  glfwSetDropCallback(window_, on_drop);
  context_ = std::make_unique<Context>(window_);
  try {
    context_->make_current();
  } catch (...) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw;
  }
  glfwSwapInterval(1);  // vsync: an idle editor should not spin a core
}

GlfwPlatform::~GlfwPlatform() {
  if (imgui_ready_) shutdown_imgui();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

GlContext& GlfwPlatform::context() {
  return *context_;
}

void GlfwPlatform::init_imgui() {
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  imgui_ready_ = true;
}

void GlfwPlatform::shutdown_imgui() {
  if (!imgui_ready_) return;
  ImGui_ImplGlfw_Shutdown();
  imgui_ready_ = false;
}

void GlfwPlatform::poll_events() {
  glfwPollEvents();
}

void GlfwPlatform::new_frame() {
  ImGui_ImplGlfw_NewFrame();
}

void GlfwPlatform::present() {
  glfwSwapBuffers(window_);
}

bool GlfwPlatform::close_requested() const {
  return glfwWindowShouldClose(window_);
}

void GlfwPlatform::cancel_close() {
  glfwSetWindowShouldClose(window_, GLFW_FALSE);
}

std::vector<std::string> GlfwPlatform::take_dropped_files() {
  std::vector<std::string> files = std::move(dropped_);
  dropped_.clear();
  return files;
}

void GlfwPlatform::set_title(const std::string& title) {
  glfwSetWindowTitle(window_, title.c_str());
}

int GlfwPlatform::letter_key(char upper_case_letter) const {
  return upper_case_letter;  // GLFW_KEY_A..GLFW_KEY_Z are the ASCII upper-case codes
}

void GlfwPlatform::window_size(int& width, int& height) const {
  glfwGetWindowSize(window_, &width, &height);
}

}  // namespace sg
