// The steps every Graphviz figure shares (Figs. 2-4): the graph's common attributes before
// layout, and after layout the rendering to SVG, DOT and PNG at a resolution that keeps the
// PNG within the style's size limits, plus reading back where the nodes went. Internal to
// render/.
#pragma once

#include <utility>
#include <vector>

#include "render/graph_figures.h"
#include "render/graphviz_session.h"

namespace sg {

// White background, margins, fonts, edges drawn under the nodes.
void prepare_figure_graph(GraphvizSession& gv, const FigureStyle& style);

// "x,y!" in points: a position the "nop" engine keeps as it is.
std::string pinned_position(LayoutPoint p);

// The figure of a laid-out session; nodes lists the graph nodes to report (extra nodes such as
// posture images are drawn but not listed).
GraphFigure finish_graph_figure(GraphvizSession& gv,
                                const std::vector<std::pair<NodeId, Agnode_t*>>& nodes,
                                const FigureStyle& style);

}  // namespace sg
