// Where the nodes of a motion graph go on paper: a Graphviz layout returned as plain data
// (node centres and sizes, edge curves, the bounding box, all in points with y up, as
// Graphviz reports them), so that the figures and the desktop app's graph view draw the same
// picture. Nothing here exposes Graphviz types.
//
// Engine: motion graphs of periodic motions are rings with many local cross-links (the
// crawl's 158 nodes / 709 edges here). Measured on this machine: neato lays that out in 0.3 s
// and shows the cycle as a ring; dot took 9 s and a 7,000 px tall drawing, and STACK.md
// measured dot at 176 s on a random 300-node graph. So Automatic picks neato, and sfdp (0.13 s
// at 300 nodes, near-linear) above LayoutOptions::sfdp_above_nodes; dot only when asked for,
// with its network-simplex and crossing-minimisation passes bounded (nslimit, mclimit,
// searchsize) so that even a bad graph finishes in seconds. Overlaps are removed with
// Graphviz's Voronoi method: the default "prism" (GTS triangulation) aborted the process
// here (double free) on coincident points.
//
// Layouts are deterministic (neato and sfdp use a fixed seed). One layout at a time per
// process (see graphviz_session.h); call from a worker thread, never the UI thread.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/graph/motion_graph.h"

namespace sg {

struct LayoutPoint {
  double x = 0, y = 0;  // points (1/72 inch), y up
};

struct LayoutBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // lower left, upper right
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

struct NodePlacement {
  NodeId id = 0;
  LayoutPoint centre;
  double width = 0, height = 0;  // points
};

struct EdgeCurve {
  NodeId from = 0, to = 0;
  std::vector<LayoutPoint> bezier;  // cubic Bezier control points (1 + 3k), tail to head
  // Graphviz's "e" point: where the arrowhead's tip touches the head node. The spline then
  // ends at the arrowhead's base, short of the node. Without one, the spline runs to the node.
  bool has_arrow_tip = false;
  LayoutPoint arrow_tip;
};

struct GraphLayout {
  std::string engine;                // the Graphviz engine that placed the nodes
  LayoutBox bounds;                  // covers every node (and, in a figure, labels and legend)
  std::vector<NodePlacement> nodes;  // one per graph node, in id order
  std::vector<EdgeCurve> edges;      // in the graph's edge order (empty without curves)
  std::string spline_note;           // route_splines: how many were routed, or why none

  // The placement of node id, or nullptr when the layout has none.
  const NodePlacement* find(NodeId id) const;
};

enum class LayoutEngine { Automatic, Dot, Neato, Sfdp };

struct LayoutOptions {
  LayoutEngine engine = LayoutEngine::Automatic;
  std::size_t sfdp_above_nodes = 1500;  // Automatic: neato up to here, sfdp beyond
  double node_diameter_in = 0.38;       // fits a 4-digit id at font_size
  double font_size = 10;                // points
  double separation_pt = 4;             // extra clearance kept between nodes
  bool edge_curves = true;              // fill GraphLayout::edges
  // Route the edges as splines around the nodes (edge_splines.h: neato's router, in a child
  // process with this timeout) rather than reading back the straight edges of the layout.
  bool route_splines = false;
  double spline_timeout_s = 10;
  // How neato and sfdp keep nodes from overlapping (Graphviz's "overlap" attribute). Voronoi
  // gives the figures' clean drawings but its cost grows steeply with size (minutes for sfdp
  // at 2,000 nodes here); "false" keeps the force layout as it came out, which the desktop
  // app's zoomable view uses for large graphs (docs/app.md has the measured times).
  std::string overlap = "voronoi";
};

// The engine Automatic resolves to for a graph of this size.
LayoutEngine choose_engine(std::size_t node_count, const LayoutOptions& options);
std::string engine_name(LayoutEngine engine);

// Lays the graph out (nodes as fixed-size circles labelled with their ids, every edge).
// Throws std::runtime_error when Graphviz fails. With route_splines, an edge the router gave no
// curve (it failed or timed out: spline_note says why) has an empty bezier.
GraphLayout layout_graph(const MotionGraph& graph, const LayoutOptions& options = {});

}  // namespace sg
