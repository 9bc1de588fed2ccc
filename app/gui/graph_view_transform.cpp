#include "app/gui/graph_view_transform.h"

#include <algorithm>
#include <cmath>

namespace sg {

ScreenPoint GraphViewTransform::to_screen(LayoutPoint p) const {
  return {canvas_min.x + canvas_size.x / 2 + (p.x - centre.x) * zoom,
          canvas_min.y + canvas_size.y / 2 - (p.y - centre.y) * zoom};
}

LayoutPoint GraphViewTransform::to_layout(ScreenPoint s) const {
  return {centre.x + (s.x - canvas_min.x - canvas_size.x / 2) / zoom,
          centre.y - (s.y - canvas_min.y - canvas_size.y / 2) / zoom};
}

void GraphViewTransform::fit(const LayoutBox& bounds, double margin) {
  centre = {(bounds.x0 + bounds.x1) / 2, (bounds.y0 + bounds.y1) / 2};
  const double w = std::max(bounds.width(), 1.0), h = std::max(bounds.height(), 1.0);
  const double usable = std::max(1.0 - 2 * margin, 0.1);
  zoom = std::min(canvas_size.x * usable / w, canvas_size.y * usable / h);
  if (!(zoom > 0) || !std::isfinite(zoom)) zoom = 1;
}

void GraphViewTransform::zoom_at(ScreenPoint anchor, double factor) {
  const LayoutPoint before = to_layout(anchor);
  zoom = std::clamp(zoom * factor, 1e-4, 1e3);
  const LayoutPoint after = to_layout(anchor);
  centre.x += before.x - after.x;
  centre.y += before.y - after.y;
}

void GraphViewTransform::pan(double dx, double dy) {
  centre.x -= dx / zoom;
  centre.y += dy / zoom;
}

const NodePlacement* node_at(const GraphLayout& layout, const GraphViewTransform& view,
                             ScreenPoint s, double slack_px) {
  const NodePlacement* best = nullptr;
  double best_d = 0;
  for (const NodePlacement& n : layout.nodes) {
    const ScreenPoint c = view.to_screen(n.centre);
    const double d = std::hypot(c.x - s.x, c.y - s.y);
    const double r = n.width / 2 * view.zoom + slack_px;
    if (d <= r && (!best || d < best_d)) {
      best = &n;
      best_d = d;
    }
  }
  return best;
}

}  // namespace sg
