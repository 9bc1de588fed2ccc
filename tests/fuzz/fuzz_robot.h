// The built-in robot, loaded once per fuzzing process: the motion and side-file loaders read
// their input against a robot, and fuzzing them against the real one keeps the joint names
// in the dictionaries meaningful.
#pragma once

#include <string>

#include "core/robot/robot_loader.h"
#include "core/robot/robot_model.h"

namespace sg::fuzz {

inline const RobotModel& builtin_robot() {
  static const RobotModel robot =
      load_robot(std::string(SG_SOURCE_DIR) + "/assets/robot/humanoid22.urdf");
  return robot;
}

}  // namespace sg::fuzz
