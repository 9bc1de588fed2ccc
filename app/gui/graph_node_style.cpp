#include "app/gui/graph_node_style.h"

namespace sg {

NodeStyle node_style(const Node& node, double hue, bool trace) {
  NodeStyle s;
  if (!trace) {
    s.state = NodeState::Recorded;
    s.fill = hsv_to_rgb(hue, kVividSaturation, 1.0);
    s.outline = hsv_to_rgb(hue, 1.0, 0.55);
  } else if (node.origin == Origin::Online) {
    s.state = NodeState::OnlineOnly;
    s.filled = false;
    s.outline = hsv_to_rgb(hue, 1.0, 0.9);
    s.outline_px = 2.5f;
  } else if (node.visits > 0) {
    s.state = NodeState::Visited;
    s.fill = hsv_to_rgb(hue, kVividSaturation, 1.0);
    s.outline = hsv_to_rgb(hue, 1.0, 0.55);
  } else {
    s.state = NodeState::Unvisited;
    s.fill = hsv_to_rgb(hue, kFadedSaturation, 1.0);
    s.outline = Rgb{0.55, 0.55, 0.55};
  }
  return s;
}

const char* node_state_name(NodeState state) {
  switch (state) {
    case NodeState::Recorded:
      return "recorded";
    case NodeState::Visited:
      return "visited";
    case NodeState::Unvisited:
      return "unvisited";
    case NodeState::OnlineOnly:
      return "online_only";
  }
  return "?";
}

}  // namespace sg
