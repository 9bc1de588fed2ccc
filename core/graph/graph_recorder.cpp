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
  begin_stay(commanded);
  return result;
}

void GraphRecorder::begin_stay(const Eigen::VectorXd& commanded) {
  held_targets_.clear();
  stay_has_targets_ = true;
  hold_targets(commanded);
}

void GraphRecorder::hold_targets(const Eigen::VectorXd& commanded) {
  if (!stay_has_targets_) return;
  if (commanded.size() != static_cast<Eigen::Index>(graph_.metadata().joint_names.size())) {
    stay_has_targets_ = false;  // what was held in between is unknown
    held_targets_.clear();
    return;
  }
  held_targets_.insert(held_targets_.end(), commanded.data(), commanded.data() + commanded.size());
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
    hold_targets(commanded);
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
  // The targets from entering n_* to this sample, which enters the head: the command that
  // caused the transition. A stay with a sample that came without targets has no shape.
  hold_targets(commanded);
  if (stay_has_targets_) {
    const std::size_t joints = graph_.metadata().joint_names.size();
    edge.shape.add_traversal(held_targets_.data(), held_targets_.size() / joints, joints);
  }
  result.edge = e;
  current_ = result.node;
  current_since_ = now;
  ++graph_.node(result.node).visits;
  begin_stay(commanded);
  return result;
}

}  // namespace sg
