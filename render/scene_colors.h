// Colours of the robot's collision shapes, one per shape in FSR order (link order, then shape
// order — RobotModel::fsr_names()): by body part, or by the force its touch sensor reads.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/robot/robot_model.h"
#include "render/hsv_color.h"

namespace sg {

// A colour per limb (a chain of links between branch points of the kinematic tree, so this
// works for any URDF), alternately lighter and darker along the chain so neighbouring
// segments stay apart. The root's chain (torso) is a neutral grey.
std::vector<Rgb> link_colors(const RobotModel& robot);

// Grey for an unloaded shape, through to red at max_force newtons and above.
Rgb fsr_force_color(double force, double max_force);
// One colour per FSR; forces has RobotModel::fsr_count() entries.
std::vector<Rgb> fsr_force_colors(const RobotModel& robot, const Eigen::VectorXd& forces,
                                  double max_force);

}  // namespace sg
