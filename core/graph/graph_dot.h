// Graphviz DOT text of a graph, for Figs. 2 and 4: node colour is the node's motion time on
// the HSV hue scale ("H S V" strings, each in [0, 1], which dot understands directly).
//
// Fig. 2 (an offline graph): every node filled, saturation 1.
// Fig. 4 (a replay trace, see ReplayTrace): offline nodes filled, vivid when visited online
// and faded when not; online-only nodes unfilled, outlined in their hue; online-only edges
// dashed; edges never taken online left out.
#pragma once

#include <string>

#include "core/graph/motion_graph.h"

namespace sg {

struct DotOptions {
  std::string graph_name = "motion_graph";
  bool trace_style = false;       // Fig. 4 styling; false: Fig. 2 styling
  double faded_saturation = 0.2;  // Fig. 4: offline nodes not visited online
  bool edge_labels = true;        // label each edge with its weight
};

// Hue of a node: time over the period, or over the latest node time for a motion that does
// not repeat (0 when every node is at time 0).
double node_hue(const MotionGraph& graph, NodeId id);

std::string graph_to_dot(const MotionGraph& graph, const DotOptions& options = {});

}  // namespace sg
