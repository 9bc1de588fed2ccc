// The route of heaviest transitions from a node, as the paper's Fig. 3 follows it and as
// replay takes it after pruning (Sec. II-B): from each node its heaviest out-edge
// (MotionGraph::heaviest_out_edge: taken at least once, ties to the edge made first), until
// the next node is one the route already passed (a cycle: the motion's period, or a loop
// inside it), a node has no taken out-edge, or the route has max_edges edges.
//
// And the route played back: the nodes' postures in sequence, each transition lasting the
// time replay gives it (the mode of its dwell histogram, Sec. II-B).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "core/graph/motion_graph.h"

namespace sg {

struct HeaviestRoute {
  enum class End { NoOutEdge, Repeats, LengthLimit };
  std::vector<NodeId> nodes;  // distinct, nodes[0] the start
  std::vector<EdgeId> edges;  // edges[i]: nodes[i] -> nodes[i + 1]
  End end = End::NoOutEdge;
  // End::Repeats: the heaviest out-edge of the last node, back to a node on the route.
  std::optional<EdgeId> closing_edge;

  // The route's edges, the closing edge last.
  std::vector<EdgeId> all_edges() const;
};

// Throws std::out_of_range for a start not in the graph.
HeaviestRoute heaviest_route(const MotionGraph& graph, NodeId start, std::size_t max_edges);

// The time a route's playback gives an edge: the mode of its dwell histogram; for an edge
// with no dwell recorded (or a zero mode), the head's time after the tail's, around the
// period when the motion has one; failing that, the paper's T_C (50 ms).
double transition_seconds(const MotionGraph& graph, EdgeId edge);

// Where a playback of the route is t seconds after it began: on edge `step` of
// route.all_edges(), `fraction` of the way from its tail to its head. Before 0: the start;
// past the end: the last edge's head (fraction 1). A route of one node stays there.
struct RoutePoint {
  std::size_t step = 0;
  double fraction = 0;
  NodeId tail = 0, head = 0;
  NodeId current = 0;  // the node the playback is at: the tail until the edge is done
  bool finished = false;
};
RoutePoint route_point(const MotionGraph& graph, const HeaviestRoute& route, double t);
// The whole playback's length, s.
double route_seconds(const MotionGraph& graph, const HeaviestRoute& route);
// The encoder angles at that point: the tail's and the head's, linearly in between (as
// replay moves the servo targets from tail to head over the transition, Sec. II-B).
Eigen::VectorXd route_angles(const MotionGraph& graph, const RoutePoint& point);

}  // namespace sg
