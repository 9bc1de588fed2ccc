// A motor command of replay (Sec. II-B): servo targets moving linearly from one posture to
// another over a duration (along an edge's recorded shape, if it has one), and why it was
// chosen.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>

#include "core/graph/motion_graph.h"

namespace sg {

enum class CommandKind {
  Edge,   // inside Delta of node c: its heaviest out-edge, tail angles -> head angles
  Reach,  // outside Delta (or c has no usable out-edge): current angles -> s_d over T_C
  Hold,   // no node satisfies the virtual-time rule: keep the last targets for T_C
};

struct MotorCommand {
  CommandKind kind = CommandKind::Hold;
  NodeId nearest = 0;             // c = arg min ||s_i - s||
  double nearest_distance = 0.0;  // ||s_c - s||_inf
  bool inside_delta = false;      // nearest_distance <= Delta
  std::size_t distance_axis = 0;  // the state coordinate that sets nearest_distance
  std::optional<EdgeId> edge;     // e_h, for Edge
  std::optional<NodeId> target;   // head of e_h (Edge) or n_d (Reach)
  Eigen::VectorXd from;           // servo targets at the start, radians
  Eigen::VectorXd to;             // at the end, after the target hook (servo noise)
  double issued_at = 0.0;         // player clock, seconds
  double duration = 0.0;          // seconds, at least one sample period
  // Edge, with PlayerParams::edge_shape: the recorded bend away from the straight line
  // (0 at both ends); empty: straight.
  EdgeShape shape;

  // Targets a fraction of the way (clamped to [0, 1]) from `from` to `to`, plus the shape's
  // offset there.
  Eigen::VectorXd at_fraction(double fraction) const;
};

}  // namespace sg
