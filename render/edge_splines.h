// Edges as Graphviz's splines: the edges of a finished layout routed around its nodes by
// neato's spline router, read back from the "pos" attribute Graphviz writes for each edge
// ("e,x,y s,x,y x1,y1 x2,y2 ...": the arrowhead's tip, the arrowtail's, then the cubic
// B-spline's control points, 1 + 3k of them).
//
// Why a child process (`neato -n2 -Tdot` on the layout's node positions) and not gvLayout in
// ours: Graphviz 2.43's router, measured here on ring-like graphs like ours, corrupted its heap
// and aborted (or segfaulted) on 3 of 40 random graphs, every time the graph held both a->b and
// b->a (its multi-edge path), and on one of 40 without such pairs it ran for minutes. A crash
// there would end the app, and a layout cannot be interrupted. In a child process a crash or
// a timeout costs only the curves: the edges stay straight. Each pair a->b, b->a is routed
// once and the reverse edge gets that curve reversed, which keeps the router off its
// multi-edge path. Routing obstacles are octagons inside the node circles (circles routed
// 30-60 times slower). Details and times: docs/interpretation.md.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/graph/motion_graph.h"
#include "render/graph_layout.h"

namespace sg {

// An edge's "pos" attribute, parsed: the first spline piece (Graphviz splits an edge into
// pieces, separated by ';', only around clusters). Empty when the text is malformed or its
// control points are not 1 + 3k >= 4.
struct EdgePos {
  std::vector<LayoutPoint> bezier;
  bool has_end = false, has_start = false;
  LayoutPoint end, start;  // the "e," and "s," points
};
std::optional<EdgePos> parse_edge_pos(std::string_view pos);

struct SplineRouting {
  std::size_t routed = 0;  // edges given a curve
  std::string problem;     // why none were: no neato, a crash, a timeout; empty when fine
};

// Sets layout.edges to one curve per graph edge, in the graph's edge order, routed around the
// layout's nodes; an edge the router gave nothing has an empty bezier. Waits at most timeout_s
// for the router, and kills it sooner when `cancel` (polled every few milliseconds) says so.
// layout must place every node of graph.
SplineRouting route_edge_splines(const MotionGraph& graph, GraphLayout& layout, double timeout_s,
                                 const std::function<bool()>& cancel = {});

}  // namespace sg
