#include "app/gui/imgui_session.h"

#include <glad/gl.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "app/gui/mouse_gesture.h"
#include "keyframes/io/atomic_file.h"

namespace sg {

ImGuiSession::ImGuiSession(Platform& platform, const std::string& ini_path)
    : platform_(platform), ini_path_(ini_path) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  // ImGui's own ini writer (fopen "wt", fwrite) would leave a truncated layout after a crash
  // or a full disk; without a file name it only raises io.WantSaveIniSettings and the
  // session writes the file atomically.
  io.IniFilename = nullptr;
  std::error_code ec;
  if (!ini_path_.empty() && std::filesystem::exists(ini_path_, ec))
    ImGui::LoadIniSettingsFromDisk(ini_path_.c_str());
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 2;
  style.FrameRounding = 2;
  // Textured anti-aliased lines need a bilinear atlas, and the atlas is sampled nearest
  // (sample_font_atlas_nearest): lines get their anti-aliasing from geometry instead.
  style.AntiAliasedLinesUseTex = false;
  platform_.init_imgui();
  // GLSL 3.30 to match the 3.3 core context both platforms create.
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    platform_.shutdown_imgui();
    ImGui::DestroyContext();
    throw std::runtime_error("Dear ImGui's OpenGL 3 backend did not start");
  }
}

ImGuiSession::~ImGuiSession() {
  save_layout();  // what ImGui's shutdown does with a file name
  ImGui_ImplOpenGL3_Shutdown();
  platform_.shutdown_imgui();
  ImGui::DestroyContext();
}

void ImGuiSession::begin_frame(const MouseState* scripted_mouse) {
  ImGui_ImplOpenGL3_NewFrame();  // makes the font atlas's texture on the first frame
  sample_font_atlas_nearest();
  platform_.new_frame();
  if (scripted_mouse) apply_mouse_state(*scripted_mouse);
  ImGui::NewFrame();
}

void ImGuiSession::end_frame() {
  ImGui::Render();
  if (ImGui::GetIO().WantSaveIniSettings) save_layout();
}

void ImGuiSession::save_layout() {
  ImGui::GetIO().WantSaveIniSettings = false;  // ImGui leaves clearing it to the application
  if (ini_path_.empty()) return;
  std::size_t size = 0;
  const char* ini = ImGui::SaveIniSettingsToMemory(&size);
  try {
    write_file_atomically(ini_path_, std::string(ini, size));
  } catch (const std::exception& e) {
    // The layout is a convenience: say so once, not at every change of a window.
    if (!layout_error_shown_)
      std::fprintf(stderr, "sensegraph gui: layout not saved: %s\n", e.what());
    layout_error_shown_ = true;
  }
}

// ImGui draws every glyph at whole pixels with one texel to a pixel, and every solid shape
// with the atlas's white texel, so nearest sampling gives the pixels of bilinear sampling.
// The backend asks for bilinear, and on llvmpipe (headless, CI) a bilinear lookup is most of
// the cost of each of the UI's fragments: nearest took a fifth off the whole UI frame
// (docs/app.md).
void ImGuiSession::sample_font_atlas_nearest() {
  const auto texture =
      static_cast<GLuint>(reinterpret_cast<std::uintptr_t>(ImGui::GetIO().Fonts->TexID));
  if (texture == 0 || texture == nearest_font_texture_) return;
  GLint bound = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(bound));
  nearest_font_texture_ = texture;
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
