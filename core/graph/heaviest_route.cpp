#include "core/graph/heaviest_route.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sg {

namespace {

constexpr double kT_C = 0.05;  // the paper's T_C, s: the fallback transition time

}  // namespace

std::vector<EdgeId> HeaviestRoute::all_edges() const {
  std::vector<EdgeId> out = edges;
  if (closing_edge) out.push_back(*closing_edge);
  return out;
}

HeaviestRoute heaviest_route(const MotionGraph& graph, NodeId start, std::size_t max_edges) {
  if (start >= graph.node_count())
    throw std::out_of_range("node " + std::to_string(start) + " is not in the graph (it has " +
                            std::to_string(graph.node_count()) + " nodes)");
  HeaviestRoute route;
  route.nodes.push_back(start);
  std::vector<bool> on_route(graph.node_count(), false);
  on_route[start] = true;
  for (;;) {
    const std::optional<EdgeId> e = graph.heaviest_out_edge(route.nodes.back());
    if (!e) {
      route.end = HeaviestRoute::End::NoOutEdge;
      break;
    }
    const NodeId next = graph.edge(*e).to;
    if (on_route[next]) {
      route.end = HeaviestRoute::End::Repeats;
      route.closing_edge = *e;
      break;
    }
    if (route.edges.size() >= max_edges) {
      route.end = HeaviestRoute::End::LengthLimit;
      break;
    }
    on_route[next] = true;
    route.edges.push_back(*e);
    route.nodes.push_back(next);
  }
  return route;
}

double transition_seconds(const MotionGraph& graph, EdgeId edge) {
  const Edge& e = graph.edge(edge);
  if (!e.dwell.empty() && e.dwell.mode() > 0) return e.dwell.mode();
  double dt = graph.node(e.to).time - graph.node(e.from).time;
  const double period = graph.metadata().period;
  if (period > 0) dt = std::fmod(std::fmod(dt, period) + period, period);
  return dt > 0 ? dt : kT_C;
}

double route_seconds(const MotionGraph& graph, const HeaviestRoute& route) {
  double total = 0;
  for (const EdgeId e : route.all_edges()) total += transition_seconds(graph, e);
  return total;
}

RoutePoint route_point(const MotionGraph& graph, const HeaviestRoute& route, double t) {
  RoutePoint p;
  const std::vector<EdgeId> edges = route.all_edges();
  if (edges.empty()) {
    p.tail = p.head = p.current = route.nodes.at(0);
    p.finished = true;
    return p;
  }
  double begin = 0;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const double length = transition_seconds(graph, edges[i]);
    const Edge& e = graph.edge(edges[i]);
    if (t < begin + length || i + 1 == edges.size()) {
      p.step = i;
      p.fraction = std::clamp((t - begin) / length, 0.0, 1.0);
      p.tail = e.from;
      p.head = e.to;
      p.finished = t >= begin + length;
      p.current = p.finished ? e.to : e.from;
      return p;
    }
    begin += length;
  }
  return p;  // not reached: the loop returns on its last edge
}

Eigen::VectorXd route_angles(const MotionGraph& graph, const RoutePoint& point) {
  const Eigen::VectorXd& a = graph.node(point.tail).angles;
  const Eigen::VectorXd& b = graph.node(point.head).angles;
  return a + point.fraction * (b - a);
}

}  // namespace sg
