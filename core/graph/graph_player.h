// Motion reproduction, Sec. II-B. At each decision, with s the sensed state and t* the
// virtual time:
//
//   c <- arg min_i ||s_i - s||_inf
//   if ||s_c - s|| <= Delta and c has a taken out-edge to a node later than t*:
//     e_h <- the heaviest such out-edge of c; targets go linearly from c's angles to the
//     head's angles over the mode of e_h's dwell histogram; t* <- n_b^t (b = head of e_h)
//   else:
//     d <- arg min_i ||s_i - s|| such that n_i is later than t* (virtual_time_rule.h)
//     targets go linearly from the sensed angles to s_d's angles over T_C; t* <- n_d^t
//     (no such d: the next node in motion time; none at all: hold the last targets for T_C)
//
// "Angles" of a node above are, by default, the servo targets the recording commanded when
// the node was made (Node::commanded, PlayerParams::command_recorded_targets): each edge
// "represents a motor command", and with the paper's PID servos the commanded and the sensed
// angles agree at rest, with ours they differ by the load's standing error.
//
// Decisions in this implementation (docs/interpretation.md):
//  - the time component of the sensed state is the virtual time t*: during replay the motion
//    has no other clock, and t* is "the current time" by the paper's own definition;
//  - a command runs to its end before the next decision: re-deciding at every 1-2 ms sample
//    would restart the linear targets each time and the robot would never leave a node;
//  - a node within Delta without a usable out-edge is treated like an unknown state;
//  - "later than t*" is the paper's time rule read on the cycle, and it applies to the edge
//    branch too: an edge back in time (learnt because a hypercube spans +-100 ms of motion
//    time) would set t* back and loop; this also means the tail of the edge just executed,
//    when the robot is still in it (a failed transition), does not take that edge again;
//  - targets are held by the caller for one sample period, so step() returns where the
//    linear reference is at the END of that period; the last sample of a command sends
//    exactly the command's final posture.
//
// Driving it from a simulation sampling the sensors every sample_period seconds:
//
//   GraphPlayer player(pruned_graph);
//   player.set_target_hook([&](Eigen::VectorXd& q) { add_servo_noise(q); });  // optional
//   player.begin(encoders(), fsrs(), clock);
//   loop: servo_targets = player.step(encoders(), fsrs(), clock);
//         step the simulation sample_period seconds; clock += sample_period;
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/graph/decision.h"
#include "core/graph/motion_graph.h"
#include "core/graph/motor_command.h"
#include "core/graph/nearest_node_index.h"
#include "core/graph/online_learning.h"
#include "core/graph/replay_trace.h"
#include "core/graph/virtual_time_rule.h"

namespace sg {

struct PlayerParams {
  // Seconds. Negative: 90 % of the graph's period, as in the paper; infinite (the restart
  // case never fires) for a motion that is not periodic.
  double Theta = -1.0;
  double T_C = 0.05;           // seconds, duration of commands issued outside Delta
  double sample_period = 0.0;  // seconds between step() calls; 0: the graph's sample period
  IndexKind index = IndexKind::KdTree;
  bool record_trace = true;       // keep the Fig. 4 bookkeeping (one more search per sample)
  bool record_decisions = false;  // keep every Decision (decisions()); the counts are always kept
  // Readings the robustness study compared (docs/robustness.md, docs/interpretation.md
  // "The robustness study"). The defaults are what it chose on its training seeds:
  //  - command_recorded_targets (on): edge and reach commands go to the servo targets the
  //    recording commanded when each node was made (Node::commanded), not to the encoder
  //    angles it read. "Each edge represents a motor command": with the paper's PID servos
  //    the two agree at rest, with our P servos the load's standing error lies between them,
  //    and commanding the readings drops that error. A node without them (a version 1 file)
  //    falls back to its angles. Off: the angles, the paper's text read literally.
  //  - advancing_state_time (off): the time component of the sensed state is t* plus the clock
  //    time since the current command was issued, instead of t* frozen at the command's
  //    issue. It helped friction and rough terrain on the training seeds but fails the
  //    sit-down motion's physics test (MoreMotions.SittingDown...: the replay runs ahead of
  //    a motion that does not repeat), so it is not the default.
  //  - reach_from_targets (off): reach commands start from the last commanded targets instead
  //    of the sensed angles (the paper's "current angles").
  //  - reach_takes_time_ahead (off): a reach command lasts its target's time ahead of t*
  //    when that is shorter than T_C, instead of T_C always. The paper's reach "spans over a
  //    constant time T_C"; the robustness study tests whether reaches that move t* less than
  //    their T_C are what slows one half of the cycle (docs/robustness.md f).
  //  - edge_shape (off): an edge command follows the shape the recorded targets had while
  //    the transition was taken (Edge::shape, EdgeShape) instead of the straight line between
  //    the two nodes' targets, which Sec. II-A takes "for simplicity" when the sampling is
  //    fast and Delta small. A graph without shapes (files before version 3) plays straight.
  // Online learning (online_learning.h): the cap of the protection rule, and whether the
  // trace keeps the servo targets the player was sending at each sample, so the Online nodes
  // it makes carry a motor command (Node::commanded) and a learnt graph can be replayed. On a
  // graph never learnt on the cap changes nothing.
  double online_share_cap = kDefaultOnlineShareCap;
  bool trace_commands = false;
  bool reach_from_targets = false;
  bool advancing_state_time = false;
  bool command_recorded_targets = true;
  bool reach_takes_time_ahead = false;
  bool edge_shape = false;
};

struct PlayerStats {
  std::int64_t edge_commands = 0;
  std::int64_t reach_commands = 0;
  std::int64_t hold_commands = 0;
  // Edge commands after which the robot was still in the edge's tail node (then the
  // virtual-time rule chooses the next command).
  std::int64_t stalled_edges = 0;
  // Completed Edge and Reach commands and the clock time from each one's issue to the next
  // decision (its duration rounded up to whole samples).
  std::int64_t transitions = 0;
  double transition_time_sum = 0.0;
  // Every decision, counted by branch and by the channel that set its distance.
  DecisionCounts decisions;
  // How far t* moved forward in motion time (around the cycle, for a periodic motion) over
  // all decisions, and the player clock time since begin(): their ratio is the replay's own
  // tempo, 1 when it keeps the key-frames' pace.
  double virtual_time_advance = 0.0;
  double elapsed = 0.0;

  // Mean state-transition time t_T (Sec. III-C: 45 ms in the paper), seconds; 0 before the
  // first transition completes.
  double mean_transition_time() const {
    return transitions > 0 ? transition_time_sum / static_cast<double>(transitions) : 0.0;
  }
  // Motion seconds per clock second; 0 before any clock time has passed.
  double tempo() const { return elapsed > 0.0 ? virtual_time_advance / elapsed : 0.0; }
};

class GraphPlayer {
 public:
  using TargetHook = std::function<void(Eigen::VectorXd& target)>;

  // graph must not be empty and must outlive the player. Pruned or not: the heaviest out-edge
  // is chosen either way.
  explicit GraphPlayer(const MotionGraph& graph, PlayerParams params = {});
  ~GraphPlayer();

  // Called on the final target angles of every newly issued Edge or Reach command, before it
  // is executed: where servo noise eta(v) (Sec. III-C) goes in.
  void set_target_hook(TargetHook hook) { hook_ = std::move(hook); }

  // Starts a replay at the sensed state with t* = virtual_time; resets the command and the
  // statistics (the trace, if kept, accumulates over replays). The first step() decides.
  void begin(const Eigen::VectorXd& angles, const Eigen::VectorXd& forces, double now,
             double virtual_time = 0.0);

  // One sensor sample: returns the servo targets to hold until the next sample.
  const Eigen::VectorXd& step(const Eigen::VectorXd& angles, const Eigen::VectorXd& forces,
                              double now);

  double virtual_time() const { return virtual_time_; }
  const MotorCommand& command() const { return command_; }
  const Eigen::VectorXd& targets() const { return targets_; }
  const PlayerStats& stats() const { return stats_; }
  double Theta() const { return time_rule_.Theta(); }
  double T_C() const { return params_.T_C; }
  double sample_period() const { return sample_period_; }
  // The Fig. 4 bookkeeping; null when record_trace is off.
  const ReplayTrace* trace() const { return trace_.get(); }
  // Every decision since begin(), when params.record_decisions; empty otherwise.
  const std::vector<Decision>& decisions() const { return decisions_; }

 private:
  void decide(const SensoryState& sensed, double now);
  bool command_finished(double now) const;
  // The angles a command sends the robot towards node id (params_.command_recorded_targets).
  const Eigen::VectorXd& command_angles(NodeId id) const;
  std::optional<NodeId> next_node_in_time(double t_star) const;
  std::size_t distance_axis(const Eigen::VectorXd& s, NodeId c) const;
  void note_decision(const MotorCommand& cmd, double t_star_before);

  const MotionGraph& graph_;
  PlayerParams params_;
  VirtualTimeRule time_rule_;
  double sample_period_;
  std::unique_ptr<NearestNodeIndex> index_;
  std::unique_ptr<ReplayTrace> trace_;
  TargetHook hook_;

  bool started_ = false;
  bool has_command_ = false;
  double virtual_time_ = 0.0;  // t*
  MotorCommand command_;
  Eigen::VectorXd targets_;
  double begun_at_ = 0.0;
  PlayerStats stats_;
  std::vector<Decision> decisions_;
};

}  // namespace sg
