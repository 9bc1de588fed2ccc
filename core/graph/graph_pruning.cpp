#include "core/graph/graph_pruning.h"

#include "core/graph/virtual_time_rule.h"

namespace sg {

MotionGraph prune(const MotionGraph& graph) {
  const VirtualTimeRule rule(graph.metadata());
  GraphMetadata metadata = graph.metadata();
  metadata.pruned = true;
  MotionGraph out(std::move(metadata));
  for (const Node& n : graph.nodes()) {
    const NodeId id = out.add_node(SensoryState{n.angles, n.forces, n.time}, n.created_at,
                                   n.execution, n.origin, n.commanded);
    out.node(id).visits = n.visits;
  }
  // Walking edges in id order keeps the surviving edges in their original relative order.
  for (EdgeId e = 0; e < graph.edge_count(); ++e) {
    const Edge& edge = graph.edge(e);
    const double tail_time = graph.node(edge.from).time;
    if (heaviest_later_out_edge(graph, edge.from, tail_time, rule) != e) continue;
    const EdgeId kept = out.add_edge(edge.from, edge.to, edge.origin);
    out.edge(kept).weight = edge.weight;
    out.edge(kept).dwell.add(edge.dwell.mode_bin(), edge.weight);
    out.edge(kept).shape = edge.shape;
  }
  return out;
}

MotionGraph prune_unless_pruned(const MotionGraph& graph) {
  return graph.metadata().pruned ? graph : prune(graph);
}

}  // namespace sg
