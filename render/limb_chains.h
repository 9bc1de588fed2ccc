// The robot's kinematic tree seen as limbs: chains of links between branch points. Any URDF
// works (nothing here knows arm or leg names). The renderer colours by limb and alternates
// between neighbouring segments of a limb (colour shade, and a depth offset that settles which
// of two coplanar faces shows where neighbouring boxes overlap at a joint).
#pragma once

#include <vector>

#include "core/robot/robot_model.h"

namespace sg {

struct LimbPosition {
  int limb = -1;    // -1: the root's chain; else 0, 1, ... in link order
  int segment = 0;  // how many links with shapes come before this one on its limb
};

// One entry per link.
std::vector<LimbPosition> limb_positions(const RobotModel& robot);

}  // namespace sg
