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
  }
  void observe(const SensoryState& sensed, double now,
               const Eigen::VectorXd& commanded = Eigen::VectorXd()) {
    recorder_.observe(sensed, now, commanded);
  }

  const MotionGraph& graph() const { return graph_; }
  // Offline nodes entered at least once during replay, in id order.
  std::vector<NodeId> visited_offline_nodes() const;
  // Nodes made online (states that matched no node within Delta), in id order.
  std::vector<NodeId> online_nodes() const;

 private:
  MotionGraph graph_;
  GraphRecorder recorder_;  // records into graph_
};

}  // namespace sg
