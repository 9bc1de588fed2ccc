#include "app/gui/canvas_layer.h"

#include <glad/gl.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>

namespace sg {

ImDrawList& CanvasLayer::begin(ImVec2 origin, ImVec2 size) {
  if (!list_) list_ = std::make_unique<ImDrawList>(ImGui::GetDrawListSharedData());
  list_->_ResetForNewFrame();
  list_->Flags = ImGui::GetWindowDrawList()->Flags;  // anti-aliasing as the window's
  list_->PushTextureID(ImGui::GetIO().Fonts->TexID);
  list_->PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y));
  origin_ = origin;
  size_ = size;
  // Truncated, as the OpenGL 3 backend sizes its viewport.
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  width_ = std::max(1, static_cast<int>(size.x * scale.x));
  height_ = std::max(1, static_cast<int>(size.y * scale.y));
  // Made (or resized) now, so that show() can put its texture on this frame's lists; the
  // texture keeps its name when it is resized.
  target_.bind(width_, height_);
  OffscreenTexture::unbind();
  pending_ = true;
  return *list_;
}

void CanvasLayer::show(ImDrawList* dl) const {
  if (!target_.texture()) return;
  // GL rows go bottom-up, hence the flipped v; one texel to a pixel, sampled nearest.
  dl->AddImage(reinterpret_cast<ImTextureID>(target_.texture()), origin_,
               ImVec2(origin_.x + size_.x, origin_.y + size_.y), ImVec2(0, 1), ImVec2(1, 0));
}

void CanvasLayer::render() {
  if (!pending_) return;
  pending_ = false;
  target_.bind(width_, height_);
  glViewport(0, 0, width_, height_);
  // Transparent: what the panel draws first (the graph's paper) makes it opaque, and ImGui's
  // blending keeps the alpha a pixel reaches, so the image shows as the list would have.
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  ImDrawList* lists[] = {list_.get()};
  ImDrawData data;
  data.Valid = true;
  data.CmdLists = lists;
  data.CmdListsCount = 1;
  data.TotalVtxCount = list_->VtxBuffer.Size;
  data.TotalIdxCount = list_->IdxBuffer.Size;
  data.DisplayPos = origin_;
  data.DisplaySize = size_;
  data.FramebufferScale = ImGui::GetIO().DisplayFramebufferScale;
  ImGui_ImplOpenGL3_RenderDrawData(&data);
  OffscreenTexture::unbind();
}

}  // namespace sg
