// One sample of the robot's senses (Sec. II-A): what a node of the graph stands for.
#pragma once

#include <Eigen/Core>

namespace sg {

struct SensoryState {
  Eigen::VectorXd angles;  // joint encoder angles, radians, one per joint
  Eigen::VectorXd forces;  // FSR normal forces, newtons, one per touch sensor
  double time = 0.0;       // motion time, seconds (wrapped into the cycle by the Normaliser)
};

}  // namespace sg
