// Which part of the graph Fig. 3 shows. The paper's Fig. 3 is "part of the graph, relative to
// the transition between states 53 and 5", loops included (the open-loop run went 53, 0, 54,
// 0, 1, 54, 55, 3, 63, 64, 63, 3, 2, 3, 4, 5). Two ways to choose it:
//
// transition_region(from, to): every node and edge on some from -> to route at most `detour`
//   edges longer than the shortest one (so the short loops and shortcuts next to the main
//   route come along, loops longer than the detour do not), nodes ordered by distance from
//   `from` (then id).
// heaviest_walk(start, steps): the route replay takes after pruning, i.e. the heaviest
//   out-edge from each node, for at most `steps` edges, stopping where it would repeat a node;
//   with every edge among those nodes (the shortcuts and loops along the route).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "core/graph/motion_graph.h"

namespace sg {

struct GraphRegion {
  std::vector<NodeId> nodes;  // in route order
  std::vector<EdgeId> edges;  // between those nodes, in the graph's edge order
};

// Throws std::out_of_range for a start not in the graph.
GraphRegion heaviest_walk(const MotionGraph& graph, NodeId start, int steps);

// Empty when to is unreachable from from. At most max_nodes nodes: those with the smallest
// detour first, then the nearest to from. Throws std::out_of_range for ids not in the graph.
GraphRegion transition_region(const MotionGraph& graph, NodeId from, NodeId to, int detour = 2,
                              std::size_t max_nodes = 20);

}  // namespace sg
