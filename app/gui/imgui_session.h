// Dear ImGui's context and its OpenGL 3 renderer backend for one platform, and the canonical
// frame order of the Dear ImGui examples (STYLE.md): poll events -> backend new-frame calls ->
// ImGui::NewFrame -> build windows -> ImGui::Render -> clear -> RenderDrawData -> swap.
// begin_frame() is the first half up to NewFrame, end_frame() Render, draw_frame() the clear
// and RenderDrawData; the caller builds its windows between and may draw offscreen (the 3D
// viewport's texture) after end_frame and before draw_frame.
#pragma once

#include <string>

#include "app/gui/platform.h"

namespace sg {

struct MouseState;

class ImGuiSession {
 public:
  // ini_path: where ImGui keeps the window layout ("" = nowhere, as headless does, so that a
  // script sees the default layout every time). The platform's context must be current.
  // The file is read here and written by the session, atomically (keyframes/io/atomic_file.h),
  // when ImGui asks for it and at the end: ImGui's own writer truncates the file in place.
  ImGuiSession(Platform& platform, const std::string& ini_path);
  ~ImGuiSession();
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;

  // scripted_mouse: the script's mouse (mouse_gesture.h), written over the platform's input
  // between the platform's new frame and ImGui::NewFrame; null for the platform's alone.
  void begin_frame(const MouseState* scripted_mouse = nullptr);
  void end_frame();
  void draw_frame();

 private:
  void save_layout();
  void sample_font_atlas_nearest();

  Platform& platform_;
  std::string ini_path_;
  bool layout_error_shown_ = false;
  unsigned nearest_font_texture_ = 0;  // the atlas texture whose sampling is set, 0 = none yet
};

}  // namespace sg
