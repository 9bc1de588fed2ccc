#include "core/graph/graph_recorder.h"

#include "core/graph/node_centre_index.h"

#include <stdexcept>
#include <vector>

namespace sg {

GraphRecorder::GraphRecorder(MotionGraph& graph, RecorderOptions options)
    : graph_(graph), options_(options), index_(index_node_centres(graph, options.index)) {}

NodeId GraphRecorder::make_node(const SensoryState& state, double now,
                                const Eigen::VectorXd& commanded) {
  const NodeId id = graph_.add_node(state, now, execution_, options_.origin, commanded);
  index_->add(graph_.node(id).centre);
  return id;
}

Observation GraphRecorder::begin_execution(const SensoryState& state, double now,
                                           const Eigen::VectorXd& commanded) {
  execution_ = graph_.metadata().executions;
  graph_.count_execution();
  const Eigen::VectorXd s = graph_.normaliser().normalise(state);
  Observation result;
  const auto nearest = index_->nearest(s);
  if (nearest && nearest->distance <= graph_.metadata().Delta) {
    result.kind = Observation::Kind::Moved;
    result.node = nearest->index;
  } else {
    result.kind = Observation::Kind::Created;
    result.node = make_node(state, now, commanded);
  }
  current_ = result.node;
  current_since_ = now;
  ++graph_.node(result.node).visits;
  return result;
}

Observation GraphRecorder::observe(const SensoryState& state, double now,
                                   const Eigen::VectorXd& commanded) {
  if (!current_) throw std::logic_error("GraphRecorder::observe before begin_execution");
  const Eigen::VectorXd s = graph_.normaliser().normalise(state);
  const StateMetric& metric = index_->metric();
  const double Delta = graph_.metadata().Delta;
  const NodeId from = *current_;
  // First test of the algorithm: still inside n_*'s hypercube. This is what rules out self
  // loops: a transition only happens to a node other than n_*.
  if (metric.distance(graph_.node(from).centre.data(), s.data(), Delta) <= Delta) {
    return Observation{Observation::Kind::Stayed, from, std::nullopt};
  }
  Observation result;
  const auto nearest = index_->nearest(s);
  // When several nodes are within Delta the nearest is taken (hypercubes may overlap, as
  // centres are only more than Delta from the node current when they were made).
  if (nearest && nearest->distance <= Delta) {
    result.kind = Observation::Kind::Moved;
    result.node = nearest->index;
  } else {
    result.kind = Observation::Kind::Created;
    result.node = make_node(state, now, commanded);
  }
  const std::optional<EdgeId> existing = graph_.find_edge(from, result.node);
  const EdgeId e = existing ? *existing : graph_.add_edge(from, result.node, options_.origin);
  Edge& edge = graph_.edge(e);
  edge.weight += 1;
  edge.dwell.record(now - current_since_);
  result.edge = e;
  current_ = result.node;
  current_since_ = now;
  ++graph_.node(result.node).visits;
  return result;
}

}  // namespace sg
