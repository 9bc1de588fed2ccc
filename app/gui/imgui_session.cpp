#include "app/gui/imgui_session.h"

#include <glad/gl.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <stdexcept>

namespace sg {

ImGuiSession::ImGuiSession(Platform& platform, const std::string& ini_path)
    : platform_(platform), ini_path_(ini_path) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = ini_path_.empty() ? nullptr : ini_path_.c_str();
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 2;
  style.FrameRounding = 2;
  platform_.init_imgui();
  // GLSL 3.30 to match the 3.3 core context both platforms create.
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    platform_.shutdown_imgui();
    ImGui::DestroyContext();
    throw std::runtime_error("Dear ImGui's OpenGL 3 backend did not start");
  }
}

ImGuiSession::~ImGuiSession() {
  ImGui_ImplOpenGL3_Shutdown();
  platform_.shutdown_imgui();
  ImGui::DestroyContext();
}

void ImGuiSession::begin_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  platform_.new_frame();
  ImGui::NewFrame();
}

void ImGuiSession::end_frame() {
  ImGui::Render();
}

void ImGuiSession::draw_frame() {
  GlContext& gl = platform_.context();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, gl.width(), gl.height());
  glClearColor(0.10f, 0.10f, 0.11f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace sg
