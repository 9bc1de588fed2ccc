// The script's mouse (mouse_gesture.h) written into Dear ImGui 1.86's legacy mouse input.
#include <imgui.h>

#include <cfloat>

#include "app/gui/mouse_gesture.h"

namespace sg {

void apply_mouse_state(const MouseState& state) {
  if (!state.active) return;
  ImGuiIO& io = ImGui::GetIO();
  // What a platform backend writes each frame, overwritten: the GLFW backend's pointer in a
  // scripted window, the headless platform's "no pointer".
  io.MousePos = state.on_screen ? ImVec2(state.at.x, state.at.y) : ImVec2(-FLT_MAX, -FLT_MAX);
  for (std::size_t b = 0; b < state.down.size(); ++b) io.MouseDown[b] = state.down[b];
  io.MouseWheel = state.wheel;
  io.MouseWheelH = state.wheel_h;
}

void hold_mouse_modifiers(const MouseState& state) {
  // No platform writes these each frame (the GLFW backend on key events only), so what is
  // written here stays until written again, as set_key_chord's do.
  ImGuiIO& io = ImGui::GetIO();
  io.KeyCtrl = state.ctrl;
  io.KeyShift = state.shift;
  io.KeyAlt = state.alt;
}

}  // namespace sg
