// The hand-made graph that the replay-trace and online-learning tests share: one joint
// (3 sigma = 1 rad, so 1 rad = 1 normalised unit), a 1 s time scale so that the short times
// here hardly count, Delta = 2, 10 ms samples; and an offline chain n0 (0 rad) -> n1 (3 rad)
// -> n2 (6 rad), at 0, 0.05 and 0.1 s, weight 4 each. Included by one test file per target.
#pragma once

#include <Eigen/Core>

#include "core/graph/motion_graph.h"

namespace sg::one_joint {

inline GraphMetadata metadata() {
  GraphMetadata m;
  m.joint_names = {"hip"};
  m.encoder_sigma = Eigen::VectorXd::Constant(1, 1.0 / 3.0);
  m.fsr_sigma = Eigen::VectorXd(0);
  m.time_scale = 1.0;
  m.sample_period = 0.01;
  m.dwell_bin_width = 0.01;
  return m;
}

inline Eigen::VectorXd q(double a) {
  return Eigen::VectorXd::Constant(1, a);
}
inline const Eigen::VectorXd kNone(0);

inline MotionGraph chain() {
  MotionGraph g(metadata());
  for (int i = 0; i < 3; ++i) g.add_node({q(3.0 * i), kNone, 0.05 * i}, 0.0, 0, Origin::Offline);
  for (NodeId i = 0; i < 2; ++i) {
    const EdgeId e = g.add_edge(i, i + 1, Origin::Offline);
    g.edge(e).weight = 4;
    g.edge(e).dwell.add(5, 4);
  }
  return g;
}

}  // namespace sg::one_joint
