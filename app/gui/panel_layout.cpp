#include "app/gui/panel_layout.h"

#include <algorithm>
#include <cmath>

namespace sg {

PanelRect default_panel_rect(Panel panel, ViewMode mode, float W, float H, float menu) {
  const float transport_h = 78;
  const float right_x = std::floor(W * 0.76f), right_w = W - right_x;
  const float body_h = H - menu;
  const float top_h = std::floor(body_h * 0.56f);
  const float mid_y = menu + top_h;
  const float mid_h = H - transport_h - mid_y;
  const float split = std::floor(right_x * 0.56f);  // viewport | graph, and dope | experiment
  const float pose_h = std::floor(body_h * 0.52f);
  switch (panel) {
    case Panel::Viewport:
      if (mode == ViewMode::Graph) return {};
      return {0, menu, mode == ViewMode::Viewport ? right_x : split, top_h};
    case Panel::Graph:
      if (mode == ViewMode::Viewport) return {};
      if (mode == ViewMode::Graph) return {0, menu, right_x, top_h};
      return {split, menu, right_x - split, top_h};
    case Panel::DopeSheet:
      return {0, mid_y, split, mid_h};
    case Panel::Experiment:
      return {split, mid_y, right_x - split, mid_h};
    case Panel::Transport:
      return {0, H - transport_h, right_x, transport_h};
    case Panel::Pose:
      return {right_x, menu, right_w, pose_h};
    case Panel::Node:
      return {right_x, menu + pose_h, right_w, body_h - pose_h};
    case Panel::Count:
      break;
  }
  return {};
}

const char* panel_title(Panel panel) {
  switch (panel) {
    case Panel::Viewport:
      return "Viewport";
    case Panel::Graph:
      return "Graph";
    case Panel::DopeSheet:
      return "Dope sheet";
    case Panel::Experiment:
      return "Experiment";
    case Panel::Transport:
      return "Transport";
    case Panel::Pose:
      return "Pose";
    case Panel::Node:
      return "Node";
    case Panel::Count:
      break;
  }
  return "?";
}

}  // namespace sg
