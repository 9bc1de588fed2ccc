#include "app/gui/headless_platform.h"

#include <glad/gl.h>
#include <imgui.h>

#include <cfloat>

namespace sg {

HeadlessPlatform::HeadlessPlatform(int width, int height) : context_(width, height) {}

void HeadlessPlatform::init_imgui() {
  // What the GLFW backend does for its window: without a map, ImGui::GetKeyIndex(ImGuiKey_Z)
  // is -1 and no shortcut can be pressed, not even by a script.
  ImGuiIO& io = ImGui::GetIO();
  static_assert(kNamedKeyBase + ImGuiKey_COUNT <= sizeof(ImGuiIO::KeysDown) / sizeof(bool));
  for (int k = 0; k < ImGuiKey_COUNT; ++k) io.KeyMap[k] = kNamedKeyBase + k;
  io.KeyMap[ImGuiKey_A] = letter_key('A');
  io.KeyMap[ImGuiKey_C] = letter_key('C');
  io.KeyMap[ImGuiKey_V] = letter_key('V');
  io.KeyMap[ImGuiKey_X] = letter_key('X');
  io.KeyMap[ImGuiKey_Y] = letter_key('Y');
  io.KeyMap[ImGuiKey_Z] = letter_key('Z');
}

void HeadlessPlatform::new_frame() {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize =
      ImVec2(static_cast<float>(context_.width()), static_cast<float>(context_.height()));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = static_cast<float>(kFrameTime);
  // No pointer: nothing hovers, so screenshots do not depend on where a mouse last was.
  io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
}

void HeadlessPlatform::present() {
  glFinish();  // the frame is complete in the offscreen buffer
}

}  // namespace sg
