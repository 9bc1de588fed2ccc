// The paper's graph figures, drawn by Graphviz to PNG and SVG in memory:
//
// Fig. 2, draw_graph_figure: the whole offline graph on a layout from graph_layout.h; node
//   fill = the node's motion time on the HSV hue scale (time_hue.h), ids inside the nodes, a
//   heading with the hue legend.
// Fig. 4, draw_trace_figure: one replay trace (core/graph/replay_trace.h) drawn on the
//   offline graph's layout, so that panels (a)-(e) keep every offline node in place. Offline
//   nodes are filled, vivid when the replay visited them and faded when not; states met only
//   online are empty nodes outlined in their hue, placed next to the offline node nearest to
//   them in the sensory space (online_placement.h). Edges the replay never took are left out;
//   offline edges are solid, online-only ones dashed.
// Fig. 3 is in path_figure.h.
//
// Nothing is written to disk here: callers write GraphFigure::png / svg atomically.
#pragma once

#include <string>

#include "core/graph/motion_graph.h"
#include "render/graph_layout.h"

namespace sg {

struct FigureStyle {
  double dpi = 96;          // of the PNG, at most; lowered until the limits below hold
  int max_width_px = 2400;  // PNG size limits
  int max_height_px = 2400;
  double pad_in = 0.2;             // white margin around the drawing
  double font_size = 10;           // node ids, points
  double faded_saturation = 0.25;  // Fig. 4: offline nodes the replay did not visit
  int legend_swatches = 12;
};

// A rendered figure and where its nodes are, so that tests (and the app) can find them.
struct GraphFigure {
  std::string png;     // bytes of a PNG file
  std::string svg;     // text of an SVG file
  std::string dot;     // the graph as laid out (DOT with pos attributes)
  GraphLayout layout;  // every node drawn, by graph node id; bounds = the whole drawing
  double pad_pt = 0;
  int width_px = 0, height_px = 0;  // of the PNG

  struct Pixel {
    double x = 0, y = 0;  // x right, y down, from the top-left corner of the PNG
  };
  Pixel to_pixel(LayoutPoint p) const;
  double pixels_per_point() const;
};

// Fig. 2. layout must place every node of graph (layout_graph(graph)).
GraphFigure draw_graph_figure(const MotionGraph& graph, const GraphLayout& layout,
                              const FigureStyle& style = {});

// Fig. 4. offline_layout: the layout of the offline graph the trace was replayed on (the trace
// keeps its node ids). title names the condition. Throws std::invalid_argument when the trace
// does not start with the layout's offline nodes.
GraphFigure draw_trace_figure(const MotionGraph& trace, const GraphLayout& offline_layout,
                              const std::string& title, const FigureStyle& style = {});

}  // namespace sg
