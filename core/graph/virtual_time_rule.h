// The virtual-time rule of Sec. II-B, in one place. The paper applies it to the else-branch:
// "forcing the algorithm to choose the closest node with a time higher than the virtual time
// is sufficient to avoid the robot to get stuck in such loops", with "transitions accepted
// also toward nodes with a highly smaller time, so that the motion can restart" (more than
// Theta before t*).
//
// Two readings of ours (docs/interpretation.md, (10) and (11)):
//  - It also applies to the edge branch and to pruning. A node's time is the instant that
//    created it, but its hypercube spans +-Delta * 50 ms = +-100 ms of motion time, so
//    recording also learns edges whose head is slightly EARLIER than their tail. Following
//    one sets t* back, and the else-branch then reaches forward into the same tail: the loop
//    the rule exists to prevent (measured: a replay stuck for 50 s between two nodes 36 ms
//    apart).
//  - For a periodic motion it is read on the cycle. The paper's n^t > t* is written for time
//    on a line cut at t = 0, and for a gait that cut is arbitrary: read literally, t* = 0 may
//    jump to a node at 0.9 P, which is 0.1 P BEHIND in the gait, and from there the restart
//    case jumps back to 0 — a replay looped between the two for ever under half weight. On
//    the cycle, a node is later than t* when it is ahead of t* by less than a horizon: P -
//    Theta, the horizon the paper's restart case gives at the end of the cycle, now the same
//    at every phase; but never less than one hypercube's time span 2 Delta * time_scale, so
//    that the next node recorded after any node always counts as later.
#pragma once

#include <limits>
#include <optional>

#include "core/graph/motion_graph.h"

namespace sg {

// The paper's Theta: 90 % of the period; infinite (no restart) for a motion that does not
// repeat.
inline double default_Theta(const GraphMetadata& metadata) {
  return metadata.period > 0.0 ? 0.9 * metadata.period : std::numeric_limits<double>::infinity();
}

class VirtualTimeRule {
 public:
  // Theta < 0: default_Theta. For a motion that is not periodic the rule is n^t > t*.
  explicit VirtualTimeRule(const GraphMetadata& metadata, double Theta = -1.0);

  // True when a node at node_time may follow the virtual time t_star.
  bool is_later(double node_time, double t_star) const;
  // How far ahead of t_star a node is along the cycle, in [0, period); node_time - t_star for
  // a motion that is not periodic.
  double time_ahead(double node_time, double t_star) const;

  double Theta() const { return Theta_; }
  double horizon() const { return horizon_; }  // infinite for a motion that is not periodic
  bool periodic() const { return periodic_; }

 private:
  double period_;
  double Theta_;
  double horizon_;
  bool periodic_;
};

// arg max of w_j over the node's taken out-edges whose head is later than t_star (ties: the
// edge created first). Empty when there is none.
std::optional<EdgeId> heaviest_later_out_edge(const MotionGraph& graph, NodeId id, double t_star,
                                              const VirtualTimeRule& rule);

}  // namespace sg
