// How the graph view paints a node, as the paper's figures do (render/graph_figures.cpp):
// hue = the node's motion time (Fig. 2, render/time_hue.h). During a replay (Fig. 4): offline
// nodes the replay visited vivid, offline nodes it did not visit faded, states met only online
// drawn as empty rings, and the current node ringed. Kept apart from the drawing so the rule
// is tested, and the pixel tests know what colour to expect.
#pragma once

#include "core/graph/motion_graph.h"
#include "render/hsv_color.h"

namespace sg {

enum class NodeState { Recorded, Visited, Unvisited, OnlineOnly };

struct NodeStyle {
  NodeState state = NodeState::Recorded;
  bool filled = true;
  Rgb fill;     // when filled
  Rgb outline;  // ring colour
  float outline_px = 1;
};

inline constexpr double kFadedSaturation = 0.25;  // as Fig. 4 (GraphFigureStyle)
inline constexpr double kVividSaturation = 1.0;

// trace: the graph is a replay's trace (visits count online events only).
NodeStyle node_style(const Node& node, double hue, bool trace);

const char* node_state_name(NodeState state);

}  // namespace sg
