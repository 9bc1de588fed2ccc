// The motion representation of Sec. II: a graph whose nodes are hypercubes of half-width Delta
// in the normalised sensory space and whose edges are the transitions observed between them.
// Plain data plus the lookups the recorder, the player, the file format and the figures need;
// the algorithms that build and walk it live in their own files.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/graph/dwell_histogram.h"
#include "core/graph/edge_shape.h"
#include "core/graph/normaliser.h"
#include "core/graph/sensory_state.h"

namespace sg {

using NodeId = std::size_t;
using EdgeId = std::size_t;

// Offline: learnt while recording open-loop runs (Sec. II-A). Online: met only while
// replaying through the graph (the empty nodes of Fig. 4).
enum class Origin { Offline, Online };

// How a learning replay credits what it met (online_learning.h): every transition (Count), or
// only those the robot made forward progress around (Progress).
enum class LearnRule { Count, Progress };

struct Node {
  NodeId id = 0;           // also the creation order: nodes are numbered as they are made
  Eigen::VectorXd centre;  // s_i, normalised; the hypercube centre, fixed at creation
  Eigen::VectorXd angles;  // raw encoder angles at creation, radians (in the distance)
  // Servo targets the recording held when the node was made, radians: what was commanded
  // while the encoders read `angles`. Empty when not recorded (graph files of version 1).
  // With the paper's PID servos the two agree at rest; with ours the load's error is between
  // them (docs/robustness.md, 3e).
  Eigen::VectorXd commanded;
  Eigen::VectorXd forces;   // raw FSR forces at creation, newtons
  double time = 0.0;        // n_i^t, motion time within the cycle, seconds
  double created_at = 0.0;  // recorder clock when the node was made, seconds
  int execution = 0;        // which recorded run (0-based) made it
  Origin origin = Origin::Offline;
  std::int64_t visits = 0;  // times the node became the current node n*
};

struct Edge {
  NodeId from = 0;  // tail n_A
  NodeId to = 0;    // head n_B
  // w_j: times the transition was taken. For an Offline edge, while recording; for an Online
  // edge (first seen during replay), during replay.
  std::int64_t weight = 0;
  // Online learning (online_learning.h): times replay took this Offline edge since it was
  // recorded, kept apart from w_j so that the offline knowledge stays what the recording made
  // it. 0 for Online edges (their weight is all online) and for graphs never learnt on.
  std::int64_t online_weight = 0;
  DwellHistogram dwell;  // time spent on the tail before taking it
  Origin origin = Origin::Offline;
  // How the recorded targets bent away from the straight line between the ends' targets
  // while the transition was taken; empty when not recorded (graph files before version 3).
  EdgeShape shape;
};

struct GraphMetadata {
  std::string motion_name;
  std::string robot_name;  // free-form, for people; compatibility is checked on joint names
  std::vector<std::string> joint_names;
  std::vector<std::string> fsr_names;
  Eigen::VectorXd encoder_sigma;                    // per joint, radians
  Eigen::VectorXd fsr_sigma;                        // per FSR, newtons
  double time_scale = Normaliser::kPaperTimeScale;  // seconds per normalised time unit
  double Delta = 2.0;                               // node half-width, normalised units (paper: 2)
  double period = 0.0;                              // seconds; 0 = not periodic
  double sample_period = 0.002;    // seconds between sensor samples while recording
  double dwell_bin_width = 0.002;  // seconds; normally the sample period
  int executions = 0;              // recorded runs (begin_execution calls)
  bool pruned = false;             // at most one out-edge per node, histograms reduced to mode
  int online_episodes = 0;         // replays learnt from (online_learning.h); 0: offline only
  LearnRule online_rule = LearnRule::Count;  // the rule those replays were learnt with
  // Torso orientation (roll, pitch, yaw, radians) the recorded runs started in, so a replay
  // can place the robot as the recording did (a crawl starts prone).
  Eigen::Vector3d start_rpy = Eigen::Vector3d::Zero();
};

class MotionGraph {
 public:
  // Throws std::invalid_argument when the metadata is inconsistent (sigma sizes vs names,
  // non-positive scales, Delta or sample period).
  explicit MotionGraph(GraphMetadata metadata);

  const GraphMetadata& metadata() const { return metadata_; }
  // The scales are fixed at construction (node centres depend on them); only the run counter
  // changes afterwards.
  void count_execution() { ++metadata_.executions; }
  const Normaliser& normaliser() const { return normaliser_; }

  std::size_t node_count() const { return nodes_.size(); }
  std::size_t edge_count() const { return edges_.size(); }
  const Node& node(NodeId id) const { return nodes_.at(id); }
  Node& node(NodeId id) { return nodes_.at(id); }
  const Edge& edge(EdgeId id) const { return edges_.at(id); }
  Edge& edge(EdgeId id) { return edges_.at(id); }
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<Edge>& edges() const { return edges_; }

  // Adds a node centred at the state; its time is the state's time wrapped into the cycle.
  // commanded: the servo targets held at that sample, or empty when unknown; any other size
  // than one per joint throws std::invalid_argument.
  NodeId add_node(const SensoryState& state, double created_at, int execution, Origin origin,
                  const Eigen::VectorXd& commanded = Eigen::VectorXd());
  // The node's commanded targets where they were recorded, its encoder angles otherwise.
  const Eigen::VectorXd& commanded_or_sensed(NodeId id) const {
    const Node& n = nodes_.at(id);
    return n.commanded.size() > 0 ? n.commanded : n.angles;
  }
  // Adds an edge with weight 0 and an empty histogram. Throws std::invalid_argument for a self
  // loop, a missing node or an edge that already exists.
  EdgeId add_edge(NodeId from, NodeId to, Origin origin);

  // Edges departing from a node, in creation order.
  std::span<const EdgeId> out_edges(NodeId id) const { return out_edges_.at(id); }
  // The edge from -> to, if any.
  std::optional<EdgeId> find_edge(NodeId from, NodeId to) const;
  // arg max of w_j over the node's out-edges that were taken at least once; ties go to the
  // edge created first (the transition learnt earliest). Empty when there is none.
  std::optional<EdgeId> heaviest_out_edge(NodeId id) const;

 private:
  GraphMetadata metadata_;
  Normaliser normaliser_;
  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  std::vector<std::vector<EdgeId>> out_edges_;
};

}  // namespace sg
