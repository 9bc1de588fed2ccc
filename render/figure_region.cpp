#include "render/figure_region.h"

#include <algorithm>
#include <deque>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

#include "core/graph/heaviest_route.h"

namespace sg {

namespace {

constexpr int kUnreached = std::numeric_limits<int>::max();

// Edge counts from source along the edges (forward) or against them (backward).
std::vector<int> hop_distances(const MotionGraph& graph, NodeId source, bool forward) {
  std::vector<std::vector<NodeId>> in_edges;
  if (!forward) {
    in_edges.resize(graph.node_count());
    for (const Edge& e : graph.edges()) in_edges[e.to].push_back(e.from);
  }
  std::vector<int> d(graph.node_count(), kUnreached);
  std::deque<NodeId> queue{source};
  d[source] = 0;
  while (!queue.empty()) {
    const NodeId n = queue.front();
    queue.pop_front();
    auto visit = [&](NodeId m) {
      if (d[m] != kUnreached) return;
      d[m] = d[n] + 1;
      queue.push_back(m);
    };
    if (forward) {
      for (EdgeId e : graph.out_edges(n)) visit(graph.edge(e).to);
    } else {
      for (NodeId m : in_edges[n]) visit(m);
    }
  }
  return d;
}

void check_node(const MotionGraph& graph, NodeId id) {
  if (id >= graph.node_count())
    throw std::out_of_range("node " + std::to_string(id) + " is not in the graph (it has " +
                            std::to_string(graph.node_count()) + " nodes)");
}

}  // namespace

GraphRegion heaviest_walk(const MotionGraph& graph, NodeId start, int steps) {
  check_node(graph, start);
  const HeaviestRoute route =
      heaviest_route(graph, start, static_cast<std::size_t>(std::max(steps, 0)));
  std::vector<bool> seen(graph.node_count(), false);
  for (const NodeId n : route.nodes) seen[n] = true;
  GraphRegion region{route.nodes, {}};
  for (EdgeId e = 0; e < graph.edge_count(); ++e)
    if (seen[graph.edge(e).from] && seen[graph.edge(e).to]) region.edges.push_back(e);
  return region;
}

GraphRegion transition_region(const MotionGraph& graph, NodeId from, NodeId to, int detour,
                              std::size_t max_nodes) {
  check_node(graph, from);
  check_node(graph, to);
  const std::vector<int> ahead = hop_distances(graph, from, true);
  const std::vector<int> behind = hop_distances(graph, to, false);
  if (ahead[to] == kUnreached) return {};
  const int shortest = ahead[to];
  std::vector<std::tuple<int, int, NodeId>> candidates;  // (detour, distance from `from`, id)
  for (NodeId n = 0; n < graph.node_count(); ++n) {
    if (ahead[n] == kUnreached || behind[n] == kUnreached) continue;
    const int extra = ahead[n] + behind[n] - shortest;
    if (extra <= detour) candidates.emplace_back(extra, ahead[n], n);
  }
  std::sort(candidates.begin(), candidates.end());
  if (candidates.size() > max_nodes) candidates.resize(max_nodes);
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    return std::tie(std::get<1>(a), std::get<2>(a)) < std::tie(std::get<1>(b), std::get<2>(b));
  });
  GraphRegion region;
  std::vector<bool> inside(graph.node_count(), false);
  for (const auto& c : candidates) {
    region.nodes.push_back(std::get<2>(c));
    inside[std::get<2>(c)] = true;
  }
  for (EdgeId id = 0; id < graph.edge_count(); ++id) {
    const Edge& e = graph.edge(id);
    if (inside[e.from] && inside[e.to] && ahead[e.from] + 1 + behind[e.to] <= shortest + detour)
      region.edges.push_back(id);
  }
  return region;
}

}  // namespace sg
