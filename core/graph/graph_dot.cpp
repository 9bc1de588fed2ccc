#include "core/graph/graph_dot.h"

#include <algorithm>
#include <cstdio>

namespace sg {

namespace {

// A DOT double-quoted string: only '"' and '\' need escaping.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string hsv(double h, double s, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "\"%.3f %.3f %.3f\"", h, s, v);
  return buf;
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

}  // namespace

double node_hue(const MotionGraph& graph, NodeId id) {
  double span = graph.metadata().period;
  if (span <= 0.0) {
    for (const Node& n : graph.nodes()) span = std::max(span, n.time);
  }
  if (span <= 0.0) return 0.0;
  return std::clamp(graph.node(id).time / span, 0.0, 1.0);
}

std::string graph_to_dot(const MotionGraph& graph, const DotOptions& options) {
  std::string out = "digraph " + quoted(options.graph_name) + " {\n";
  out += "  label=" + quoted(graph.metadata().motion_name) + ";\n";
  out += "  node [shape=circle, fontsize=10, penwidth=1.5];\n";
  out += "  edge [arrowsize=0.6, fontsize=8];\n";

  for (const Node& n : graph.nodes()) {
    const double hue = node_hue(graph, n.id);
    out += "  " + std::to_string(n.id) + " [label=\"" + std::to_string(n.id) + "\"";
    if (options.trace_style && n.origin == Origin::Online) {
      out += ", style=solid, color=" + hsv(hue, 1.0, 0.9);
    } else {
      const double saturation =
          options.trace_style && n.visits == 0 ? options.faded_saturation : 1.0;
      out += ", style=filled, fillcolor=" + hsv(hue, saturation, 1.0);
    }
    out += "];\n";
  }

  std::int64_t max_weight = 1;
  for (const Edge& e : graph.edges()) max_weight = std::max(max_weight, e.weight);
  for (const Edge& e : graph.edges()) {
    if (options.trace_style && e.weight == 0) continue;
    const double penwidth =
        1.0 + 3.0 * static_cast<double>(e.weight) / static_cast<double>(max_weight);
    out += "  " + std::to_string(e.from) + " -> " + std::to_string(e.to) +
           " [penwidth=" + number(penwidth);
    if (options.edge_labels) out += ", label=\"" + std::to_string(e.weight) + "\"";
    if (options.trace_style && e.origin == Origin::Online) out += ", style=dashed";
    out += "];\n";
  }
  out += "}\n";
  return out;
}

}  // namespace sg
