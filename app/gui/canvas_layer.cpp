#include "app/gui/canvas_layer.h"

#include <glad/gl.h>
#include <imgui_impl_opengl3.h>

#include <cmath>
#include <stdexcept>

namespace sg {

CanvasLayer::~CanvasLayer() {
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (texture_) glDeleteTextures(1, &texture_);
}

ImDrawList& CanvasLayer::begin(ImVec2 origin, ImVec2 size) {
  if (!list_) list_ = std::make_unique<ImDrawList>(ImGui::GetDrawListSharedData());
  list_->_ResetForNewFrame();
  list_->Flags = ImGui::GetWindowDrawList()->Flags;  // anti-aliasing as the window's
  list_->PushTextureID(ImGui::GetIO().Fonts->TexID);
  list_->PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y));
  // Named now, so that show() can put it on this frame's lists; render() gives it its size.
  if (!texture_) glGenTextures(1, &texture_);
  origin_ = origin;
  size_ = size;
  pending_ = true;
  return *list_;
}

void CanvasLayer::show(ImDrawList* dl) const {
  if (!texture_) return;
  // GL rows go bottom-up, hence the flipped v; one texel to a pixel, sampled nearest.
  dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture_)), origin_,
               ImVec2(origin_.x + size_.x, origin_.y + size_.y), ImVec2(0, 1), ImVec2(1, 0));
}

void CanvasLayer::render() {
  if (!pending_) return;
  pending_ = false;
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  // Truncated, as the OpenGL 3 backend sizes its viewport.
  const int w = std::max(1, static_cast<int>(size_.x * scale.x));
  const int h = std::max(1, static_cast<int>(size_.y * scale.y));
  if (w != width_ || h != height_) {
    if (!framebuffer_) glGenFramebuffers(1, &framebuffer_);
    // The same name is kept, so the lists built this frame still point at it.
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("canvas layer framebuffer incomplete");
    width_ = w;
    height_ = h;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, w, h);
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
  data.FramebufferScale = scale;
  ImGui_ImplOpenGL3_RenderDrawData(&data);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace sg
