// Graph construction, Sec. II-A, applied at every sensor sample of an open-loop run:
//
//   if ||s_* - s||_inf > Delta:
//     if a node n_k with ||s_k - s||_inf <= Delta exists (the nearest one, if several):
//       reinforce (w_j += 1) or add the edge n_* -> n_k;  n_* <- n_k
//     else:
//       add node n_{P+1} centred at s, and the edge n_* -> n_{P+1};  n_* <- n_{P+1}
//
// plus the dwell histograms: every transition records how long n_* had been current.
//
// Driving it from a simulation that samples the sensors every sample_period seconds:
//
//   GraphRecorder recorder(graph);
//   for each open-loop run:
//     recorder.begin_execution(sense(), clock);   // first sample of the run
//     while running: step the simulation; clock += sample_period;
//                    recorder.observe(sense(), clock);
//
// `clock` is any monotonic time in seconds (it only feeds dwell times and node creation
// times); the state's own `time` is the motion time, wrapped into the cycle by the graph.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/graph/motion_graph.h"
#include "core/graph/nearest_node_index.h"

namespace sg {

struct RecorderOptions {
  IndexKind index = IndexKind::KdTree;
  // Origin of the nodes and edges this recorder makes: Offline while learning, Online for
  // the trace of a replay (Fig. 4's empty nodes and the transitions first seen online).
  Origin origin = Origin::Offline;
};

// What one sample did to the graph.
struct Observation {
  enum class Kind {
    Stayed,   // still inside the current node's hypercube
    Moved,    // moved to an existing node (edge reinforced or added)
    Created,  // no node within Delta: a new node was made
  };
  Kind kind = Kind::Stayed;
  NodeId node = 0;             // n_* after the sample
  std::optional<EdgeId> edge;  // the edge taken, if any
};

class GraphRecorder {
 public:
  // Records into graph, which must outlive the recorder and not be changed by anyone else
  // while it records (the recorder keeps its own index of the node centres). The graph may
  // already hold nodes: further runs extend it.
  explicit GraphRecorder(MotionGraph& graph, RecorderOptions options = {});

  // Starts one run. On an empty graph this makes n_0 at the state (Sec. II-A: "initially the
  // graph consists of a single node n_0"). Otherwise n_* becomes the nearest node within Delta
  // of the state; if there is none, a new node is made without an edge -- a run that starts
  // elsewhere is not a transition from where the previous run ended. Counts one execution.
  // commanded: the servo targets held at this sample (kept by a node made here, Node::commanded),
  // or empty when the caller does not know them.
  Observation begin_execution(const SensoryState& state, double now,
                              const Eigen::VectorXd& commanded = Eigen::VectorXd());

  // One sample of the run. Throws std::logic_error before begin_execution.
  Observation observe(const SensoryState& state, double now,
                      const Eigen::VectorXd& commanded = Eigen::VectorXd());

  bool recording() const { return current_.has_value(); }
  // n_*; only meaningful while recording().
  NodeId current_node() const { return current_.value_or(0); }
  const MotionGraph& graph() const { return graph_; }

 private:
  NodeId make_node(const SensoryState& state, double now, const Eigen::VectorXd& commanded);

  MotionGraph& graph_;
  RecorderOptions options_;
  std::unique_ptr<NearestNodeIndex> index_;
  std::optional<NodeId> current_;  // n_*
  double current_since_ = 0.0;     // clock when n_* became current
  int execution_ = 0;              // of the run in progress
  // The servo targets held at each sample since n_* became current (joint-major), for the
  // shape of the edge that leaves it (EdgeShape). A stay with a sample that came without
  // them (a replay's trace, a caller that does not know them) has no shape.
  std::vector<double> held_targets_;
  bool stay_has_targets_ = false;
  void begin_stay(const Eigen::VectorXd& commanded);
  void hold_targets(const Eigen::VectorXd& commanded);
};

}  // namespace sg
