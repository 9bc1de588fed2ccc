// A part of a panel drawn with ImDrawList into a texture of its own, then shown as one image
// for as long as what it shows stays the same. The graph view's 2,000 nodes and edges are
// tens of thousands of small triangles, and llvmpipe (headless, CI) pays for each one every
// frame; the graph itself changes at most ten times a second (SimWorker copies it for the UI
// at that rate) and its view only when the user pans or zooms. Measured: docs/app.md.
//
// A frame: begin() gives a fresh draw list when the picture must change, and the panel draws
// on it in screen coordinates as on its window's list; show() puts the layer on the window's
// list either way; render(), after ImGui::Render and before the UI's draw, draws a begun list
// into the texture, so the frame shows this frame's picture. Needs a current GL context.
#pragma once

#include <imgui.h>

#include <cstdint>
#include <memory>

#include "app/gui/offscreen_texture.h"

namespace sg {

class CanvasLayer {
 public:
  CanvasLayer() = default;
  CanvasLayer(const CanvasLayer&) = delete;
  CanvasLayer& operator=(const CanvasLayer&) = delete;

  // A fresh list for the canvas [origin, origin + size] (screen points, as the window's), with
  // the window list's flags and the canvas as its clip rectangle.
  ImDrawList& begin(ImVec2 origin, ImVec2 size);
  // The layer's picture on dl over its canvas. The picture of the last begin(), or of the one
  // before it when nothing was begun this frame.
  void show(ImDrawList* dl) const;
  // Draws the list begun this frame, if any, into the texture (the caller binds nothing; the
  // default framebuffer is bound again after).
  void render();
  // Whether a picture was begun (it shows once rendered).
  bool has_picture() const { return target_.texture() != 0; }

 private:
  std::unique_ptr<ImDrawList> list_;
  ImVec2 origin_{0, 0}, size_{0, 0};
  bool pending_ = false;        // begun, not yet rendered
  int width_ = 0, height_ = 0;  // of the picture begun, in framebuffer pixels
  OffscreenTexture target_;
};

}  // namespace sg
