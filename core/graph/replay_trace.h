// Online bookkeeping for Fig. 4: which offline nodes a replay visited, which sensed states
// matched no offline node, and the transitions taken online.
//
// The trace is a copy of the offline graph whose counters (visits, edge weights, dwell
// histograms, executions) start at zero and count online events only, recorded by a
// GraphRecorder with the same Delta rule. States that match no node within Delta therefore
// become Online nodes, clustered exactly as offline recording clusters, joined by Online
// edges; offline edges keep Origin::Offline and their weight counts how often replay took
// them. A figure draws offline nodes filled (vivid when visits > 0), Online nodes empty, and
// edges with weight > 0.
#pragma once

#include <vector>

#include "core/graph/graph_recorder.h"
#include "core/graph/motion_graph.h"

namespace sg {

// One transition the trace recorded, in the order recorded: the edge taken (of the trace
// graph), the clock when it entered the head, and how long the tail had been current.
struct TraceTransition {
  EdgeId edge = 0;
  double clock = 0.0;
  double dwell = 0.0;
};

// The offline graph's nodes and edges with every counter at zero.
MotionGraph make_trace_graph(const MotionGraph& offline);

class ReplayTrace {
 public:
  explicit ReplayTrace(const MotionGraph& offline, IndexKind index = IndexKind::KdTree);
  ReplayTrace(const ReplayTrace&) = delete;
  ReplayTrace& operator=(const ReplayTrace&) = delete;

  // commanded: the servo targets held at this sample (then Online nodes and edges keep them,
  // as recording does), or empty.
  void begin(const SensoryState& sensed, double now,
             const Eigen::VectorXd& commanded = Eigen::VectorXd()) {
    recorder_.begin_execution(sensed, now, commanded);
    entered_ = now;
  }
  void observe(const SensoryState& sensed, double now,
               const Eigen::VectorXd& commanded = Eigen::VectorXd()) {
    const Observation o = recorder_.observe(sensed, now, commanded);
    if (o.edge) {
      transitions_.push_back({*o.edge, now, now - entered_});
      entered_ = now;
    }
  }

  const MotionGraph& graph() const { return graph_; }
  // Every transition since construction (over all replays), in order: what a learning rule
  // that credits single traversals needs (online_learning.h, LearnRule::Progress).
  const std::vector<TraceTransition>& transitions() const { return transitions_; }
  // Offline nodes entered at least once during replay, in id order.
  std::vector<NodeId> visited_offline_nodes() const;
  // Nodes made online (states that matched no node within Delta), in id order.
  std::vector<NodeId> online_nodes() const;

 private:
  MotionGraph graph_;
  GraphRecorder recorder_;  // records into graph_
  std::vector<TraceTransition> transitions_;
  double entered_ = 0.0;  // clock when the recorder's current node became current
};

}  // namespace sg
