#include "render/graph_figures.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "render/figure_legend.h"
#include "render/graph_figure_render.h"
#include "render/hsv_color.h"
#include "render/online_placement.h"
#include "render/time_hue.h"

namespace sg {

namespace {

constexpr double kPointsPerInch = 72.0;

// A node at its place in the layout, with the layout's size (so overlap-free stays so).
Agnode_t* placed_node(GraphvizSession& gv, const NodePlacement& p) {
  Agnode_t* n = gv.node(std::to_string(p.id));
  set_attribute(n, "pos", pinned_position(p.centre));
  set_attribute(n, "width", attribute_number(p.width / kPointsPerInch));
  set_attribute(n, "height", attribute_number(p.height / kPointsPerInch));
  return n;
}

void fill_node(Agnode_t* n, double hue, double saturation) {
  const Rgb fill = hsv_to_rgb(hue, saturation, 1.0);
  set_attribute(n, "style", "filled");
  set_attribute(n, "fillcolor", graphviz_hsv(hue, saturation, 1.0));
  set_attribute(n, "fontcolor", wants_light_text(fill) ? "white" : "black");
}

// Edge width grows with the number of times the transition was taken.
std::string pen_width(std::int64_t weight, std::int64_t max_weight, double thinnest) {
  const double f = max_weight > 0 ? static_cast<double>(weight) / max_weight : 0.0;
  return attribute_number(thinnest + 2.0 * f);
}

void prepare_node_defaults(GraphvizSession& gv) {
  set_default_attribute(gv.graph(), AGNODE, "shape", "circle");
  set_default_attribute(gv.graph(), AGNODE, "fixedsize", "true");
  set_default_attribute(gv.graph(), AGNODE, "penwidth", "1");
  set_attribute(gv.graph(), "splines", "false");
}

std::int64_t max_edge_weight(const MotionGraph& g) {
  std::int64_t m = 0;
  for (const Edge& e : g.edges()) m = std::max(m, e.weight);
  return m;
}

void check_layout_covers(const MotionGraph& graph, const GraphLayout& layout) {
  for (const Node& n : graph.nodes())
    if (!layout.find(n.id))
      throw std::invalid_argument("the layout has no place for node " + std::to_string(n.id));
}

}  // namespace

GraphFigure::Pixel GraphFigure::to_pixel(LayoutPoint p) const {
  const double sx = width_px / (layout.bounds.width() + 2 * pad_pt);
  const double sy = height_px / (layout.bounds.height() + 2 * pad_pt);
  return {(p.x - layout.bounds.x0 + pad_pt) * sx, (layout.bounds.y1 + pad_pt - p.y) * sy};
}

double GraphFigure::pixels_per_point() const {
  return width_px / (layout.bounds.width() + 2 * pad_pt);
}

GraphFigure draw_graph_figure(const MotionGraph& graph, const GraphLayout& layout,
                              const FigureStyle& style) {
  check_layout_covers(graph, layout);
  const GraphMetadata& m = graph.metadata();
  const TimeHue hue(graph);
  GraphvizSession gv("fig2");
  prepare_figure_graph(gv, style);
  prepare_node_defaults(gv);
  char counts[160];
  std::snprintf(counts, sizeof counts, "%zu nodes, %zu edges; \u0394 = %g; %d recorded executions",
                graph.node_count(), graph.edge_count(), m.Delta, m.executions);
  set_html_attribute(
      gv.graph(), "label",
      figure_heading_label({"Fig. 2: graph of the motion '" + m.motion_name + "'",
                            {counts, "edge width: times the transition was taken"}},
                           hue, style.legend_swatches,
                           heading_font_size(layout.bounds.width(), style.font_size)));

  std::vector<std::pair<NodeId, Agnode_t*>> nodes;
  for (const Node& n : graph.nodes()) {
    Agnode_t* a = placed_node(gv, *layout.find(n.id));
    fill_node(a, hue.hue(n), 1.0);
    nodes.emplace_back(n.id, a);
  }
  const std::int64_t max_weight = max_edge_weight(graph);
  for (const Edge& e : graph.edges()) {
    Agedge_t* a = gv.edge(nodes[e.from].second, nodes[e.to].second);
    set_attribute(a, "penwidth", pen_width(e.weight, max_weight, 0.6));
    set_attribute(a, "color", "gray25");
  }
  gv.layout("nop");
  GraphFigure fig = finish_graph_figure(gv, nodes, style);
  fig.layout.engine = layout.engine;
  return fig;
}

GraphFigure draw_trace_figure(const MotionGraph& trace, const GraphLayout& offline_layout,
                              const std::string& title, const FigureStyle& style) {
  const GraphLayout layout = place_online_nodes(trace, offline_layout);
  const TimeHue hue(trace);
  std::size_t offline = 0, visited = 0, online = 0, online_edges = 0, taken = 0;
  for (const Node& n : trace.nodes()) {
    if (n.origin == Origin::Online) {
      ++online;
    } else {
      ++offline;
      if (n.visits > 0) ++visited;
    }
  }
  for (const Edge& e : trace.edges()) {
    if (e.weight == 0) continue;
    ++taken;
    if (e.origin == Origin::Online) ++online_edges;
  }

  GraphvizSession gv("fig4");
  prepare_figure_graph(gv, style);
  prepare_node_defaults(gv);
  char counts[200];
  std::snprintf(counts, sizeof counts,
                "%zu of %zu offline nodes visited online; %zu states met only online; "
                "%zu transitions taken, %zu of them new",
                visited, offline, online, taken, online_edges);
  set_html_attribute(
      gv.graph(), "label",
      figure_heading_label({title,
                            {counts,
                             "filled: offline node (vivid: visited in the replay, faded: not); "
                             "empty: state met only online",
                             "solid edge: offline transition; dashed: transition new online; "
                             "transitions not taken are not drawn"}},
                           hue, style.legend_swatches,
                           heading_font_size(layout.bounds.width(), style.font_size)));

  std::vector<std::pair<NodeId, Agnode_t*>> nodes;
  for (const Node& n : trace.nodes()) {
    Agnode_t* a = placed_node(gv, *layout.find(n.id));
    const double h = hue.hue(n);
    if (n.origin == Origin::Online) {
      // Filled white rather than unfilled, so edges passing behind do not show through.
      set_attribute(a, "style", "filled");
      set_attribute(a, "fillcolor", "white");
      set_attribute(a, "color", graphviz_hsv(h, 1.0, 0.9));
      set_attribute(a, "penwidth", "2.5");
    } else if (n.visits > 0) {
      fill_node(a, h, 1.0);
    } else {
      fill_node(a, h, style.faded_saturation);
      set_attribute(a, "color", "gray55");
      set_attribute(a, "fontcolor", "gray35");
    }
    nodes.emplace_back(n.id, a);
  }
  const std::int64_t max_weight = max_edge_weight(trace);
  for (const Edge& e : trace.edges()) {
    if (e.weight == 0) continue;
    Agedge_t* a = gv.edge(nodes[e.from].second, nodes[e.to].second);
    if (e.origin == Origin::Online) {
      set_attribute(a, "style", "dashed");
      set_attribute(a, "color", "gray50");
      set_attribute(a, "penwidth", "0.7");
    } else {
      set_attribute(a, "color", "black");
      set_attribute(a, "penwidth", pen_width(e.weight, max_weight, 1.0));
    }
  }
  gv.layout("nop");
  GraphFigure fig = finish_graph_figure(gv, nodes, style);
  fig.layout.engine = offline_layout.engine;
  return fig;
}

}  // namespace sg
