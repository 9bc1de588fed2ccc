#include "app/gui/headless_platform.h"

#include <glad/gl.h>
#include <imgui.h>

#include <cfloat>

namespace sg {

HeadlessPlatform::HeadlessPlatform(int width, int height) : context_(width, height) {}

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
