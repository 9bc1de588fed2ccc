// The graph view's pan and zoom: layout points (y up, render/graph_layout.h) to screen pixels
// (y down) and back. Plain math so that hit tests and tests agree with the drawing.
#pragma once

#include "render/graph_layout.h"

namespace sg {

struct ScreenPoint {
  double x = 0, y = 0;
};

struct GraphViewTransform {
  LayoutPoint centre;  // the layout point at the middle of the canvas
  double zoom = 1;     // pixels per point
  ScreenPoint canvas_min, canvas_size;

  ScreenPoint to_screen(LayoutPoint p) const;
  LayoutPoint to_layout(ScreenPoint s) const;

  // Shows all of `bounds` with a margin (fraction of the canvas on each side).
  void fit(const LayoutBox& bounds, double margin = 0.05);
  // Zooms by factor keeping the layout point under `anchor` where it is.
  void zoom_at(ScreenPoint anchor, double factor);
  // Moves the drawing by a screen delta.
  void pan(double dx, double dy);
};

// The placement whose circle is nearest to screen point s and within its radius plus slack
// pixels, or nullptr.
const NodePlacement* node_at(const GraphLayout& layout, const GraphViewTransform& view,
                             ScreenPoint s, double slack_px = 3);

}  // namespace sg
