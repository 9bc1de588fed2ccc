#include "render/graph_figure_render.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include "render/graphviz_readback.h"

namespace sg {

namespace {

std::uint32_t big_endian_u32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

}  // namespace

void prepare_figure_graph(GraphvizSession& gv, const FigureStyle& style) {
  Agraph_t* g = gv.graph();
  set_attribute(g, "bgcolor", "white");
  set_attribute(g, "pad", attribute_number(style.pad_in));
  set_attribute(g, "fontname", "Helvetica");
  set_attribute(g, "labelloc", "t");
  set_attribute(g, "outputorder", "edgesfirst");  // nodes cover the edges that reach them
  set_default_attribute(g, AGNODE, "fontname", "Helvetica");
  set_default_attribute(g, AGNODE, "fontsize", attribute_number(style.font_size));
  set_default_attribute(g, AGEDGE, "fontname", "Helvetica");
  set_default_attribute(g, AGEDGE, "fontsize", attribute_number(0.8 * style.font_size));
  set_default_attribute(g, AGEDGE, "arrowsize", "0.5");
}

std::string pinned_position(LayoutPoint p) {
  return attribute_number(p.x) + "," + attribute_number(p.y) + "!";
}

GraphFigure finish_graph_figure(GraphvizSession& gv,
                                const std::vector<std::pair<NodeId, Agnode_t*>>& nodes,
                                const FigureStyle& style) {
  Agraph_t* g = gv.graph();
  GraphFigure fig;
  fig.layout.bounds = bounds_of(g);
  fig.pad_pt = 72.0 * style.pad_in;
  for (const auto& [id, node] : nodes) fig.layout.nodes.push_back(placement_of(node, id));
  std::sort(fig.layout.nodes.begin(), fig.layout.nodes.end(),
            [](const NodePlacement& a, const NodePlacement& b) { return a.id < b.id; });

  // SVG and DOT at Graphviz's native 72 points per inch; only the PNG gets a resolution.
  fig.svg = gv.render("svg");
  fig.dot = gv.render("dot");
  const double w_pt = fig.layout.bounds.width() + 2 * fig.pad_pt;
  const double h_pt = fig.layout.bounds.height() + 2 * fig.pad_pt;
  const double dpi = std::min(
      {style.dpi, 72.0 * (style.max_width_px - 1) / w_pt, 72.0 * (style.max_height_px - 1) / h_pt});
  // The "dpi" attribute is read when the layout starts; the layout record is where the
  // renderer looks, so setting it there changes the PNG's resolution and nothing else.
  GD_drawing(g)->dpi = dpi;
  fig.png = gv.render("png");
  if (fig.png.size() < 24) throw std::runtime_error("Graphviz wrote no PNG");
  fig.width_px = static_cast<int>(big_endian_u32(fig.png, 16));  // IHDR width, height
  fig.height_px = static_cast<int>(big_endian_u32(fig.png, 20));
  return fig;
}

}  // namespace sg
