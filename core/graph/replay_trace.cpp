#include "core/graph/replay_trace.h"

namespace sg {

MotionGraph make_trace_graph(const MotionGraph& offline) {
  GraphMetadata metadata = offline.metadata();
  metadata.executions = 0;
  // Replay runs on a pruned graph, but its trace is not one: online counting gives nodes
  // several out-edges and edges several dwell bins, which a file marked pruned may not hold
  // (graph_file_read.cpp rejects it), so a saved trace could not be loaded again.
  metadata.pruned = false;
  MotionGraph trace(std::move(metadata));
  for (const Node& n : offline.nodes()) {
    trace.add_node(SensoryState{n.angles, n.forces, n.time}, n.created_at, n.execution, n.origin,
                   n.commanded);
  }
  for (const Edge& e : offline.edges()) trace.add_edge(e.from, e.to, e.origin);
  return trace;
}

ReplayTrace::ReplayTrace(const MotionGraph& offline, IndexKind index)
    : graph_(make_trace_graph(offline)),
      recorder_(graph_, RecorderOptions{index, Origin::Online}) {}

std::vector<NodeId> ReplayTrace::visited_offline_nodes() const {
  std::vector<NodeId> out;
  for (const Node& n : graph_.nodes()) {
    if (n.origin == Origin::Offline && n.visits > 0) out.push_back(n.id);
  }
  return out;
}

std::vector<NodeId> ReplayTrace::online_nodes() const {
  std::vector<NodeId> out;
  for (const Node& n : graph_.nodes()) {
    if (n.origin == Origin::Online) out.push_back(n.id);
  }
  return out;
}

}  // namespace sg
