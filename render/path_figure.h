// Fig. 3: part of the graph with the robot's posture beside each node, each node linked to
// its picture by a dotted line. Laid out by dot from left to right along the region's route
// (figure_region.h), its edges labelled with their weights; the pictures come from a
// PostureProvider and sit in their node's column.
//
// The pictures are referenced, not embedded: the PNG has them drawn in, the SVG points at them
// by a path relative to image_dir (so the SVG must stay next to its posture pictures).
#pragma once

#include <string>
#include <vector>

#include "core/graph/motion_graph.h"
#include "render/figure_region.h"
#include "render/graph_figures.h"
#include "render/posture_provider.h"

namespace sg {

// title: what part of the graph this is. image_dir: the folder the SVG will be written to
// (posture paths under it are written relative to it). Throws std::invalid_argument for an
// empty region or ids not in the graph.
GraphFigure draw_path_figure(const MotionGraph& graph, const GraphRegion& region,
                             const PostureProvider& postures, const std::string& image_dir,
                             const std::string& title, const FigureStyle& style = {});

}  // namespace sg
