#include "render/path_figure.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "render/figure_legend.h"
#include "render/graph_figure_render.h"
#include "render/graph_layout.h"
#include "render/hsv_color.h"
#include "render/time_hue.h"

namespace sg {

namespace {

// Relative to dir when the file is inside it, so that the SVG and its pictures can move
// together; otherwise the absolute path.
std::string path_for_svg(const std::string& file, const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path abs_file = fs::absolute(file).lexically_normal();
  const fs::path abs_dir = fs::absolute(dir).lexically_normal();
  const fs::path rel = abs_file.lexically_relative(abs_dir);
  if (!rel.empty() && *rel.begin() != "..") return rel.generic_string();
  return abs_file.string();
}

}  // namespace

GraphFigure draw_path_figure(const MotionGraph& graph, const GraphRegion& region,
                             const PostureProvider& postures, const std::string& image_dir,
                             const std::string& title, const FigureStyle& style) {
  if (region.nodes.empty()) throw std::invalid_argument("Fig. 3 needs at least one node");
  for (NodeId id : region.nodes)
    if (id >= graph.node_count())
      throw std::invalid_argument("node " + std::to_string(id) + " is not in the graph");
  for (EdgeId id : region.edges)
    if (id >= graph.edge_count())
      throw std::invalid_argument("edge " + std::to_string(id) + " is not in the graph");
  const TimeHue hue(graph);
  GraphvizSession gv("fig3");
  Agraph_t* g = gv.graph();
  prepare_figure_graph(gv, style);
  set_attribute(g, "rankdir", "LR");
  set_attribute(g, "nodesep", "0.25");
  set_attribute(g, "ranksep", "0.45");
  set_attribute(g, "imagepath", std::filesystem::absolute(image_dir).string());
  set_default_attribute(g, AGNODE, "shape", "circle");
  set_default_attribute(g, AGNODE, "fixedsize", "true");
  set_default_attribute(g, AGNODE, "width", "0.5");
  set_default_attribute(g, AGNODE, "height", "0.5");
  set_html_attribute(g, "label",
                     figure_heading_label({title,
                                           {"each node is linked to a picture of its posture by "
                                            "a dotted line; edge labels: times taken offline"}},
                                          hue, style.legend_swatches, style.font_size));

  std::vector<std::pair<NodeId, Agnode_t*>> drawn;
  std::vector<Agnode_t*> by_id(graph.node_count(), nullptr);
  for (NodeId id : region.nodes) {
    if (by_id[id]) continue;  // a route may name a node twice; draw it once
    const Node& n = graph.node(id);
    Agnode_t* a = gv.node(std::to_string(id));
    const double h = hue.hue(n);
    set_attribute(a, "style", "filled");
    set_attribute(a, "fillcolor", graphviz_hsv(h, 1.0, 1.0));
    set_attribute(a, "fontcolor", wants_light_text(hsv_to_rgb(h, 1, 1)) ? "white" : "black");
    by_id[id] = a;
    drawn.emplace_back(id, a);

    const std::string picture = postures ? postures(n) : std::string();
    if (picture.empty()) continue;
    Agnode_t* p = gv.node("posture_" + std::to_string(id));
    set_attribute(p, "shape", "none");
    set_attribute(p, "label", "");
    set_attribute(p, "image", path_for_svg(picture, image_dir));
    set_attribute(p, "imagescale", "true");
    set_attribute(p, "width", "1.3");
    set_attribute(p, "height", "1.3");
    // Same rank: in a left-to-right layout the picture sits in its node's column.
    Agraph_t* column = gv.subgraph("column_" + std::to_string(id));
    set_attribute(column, "rank", "same");
    agsubnode(column, a, 1);
    agsubnode(column, p, 1);
    Agedge_t* link = gv.edge(a, p);
    set_attribute(link, "style", "dotted");
    set_attribute(link, "arrowhead", "none");
    set_attribute(link, "penwidth", "1.5");
  }
  for (EdgeId id : region.edges) {
    const Edge& e = graph.edge(id);
    if (!by_id[e.from] || !by_id[e.to]) continue;
    Agedge_t* a = gv.edge(by_id[e.from], by_id[e.to]);
    set_attribute(a, "label", std::to_string(e.weight));
  }
  gv.layout("dot");
  GraphFigure fig = finish_graph_figure(gv, drawn, style);
  fig.layout.engine = "dot";
  return fig;
}

}  // namespace sg
