// Forward kinematics of a RobotModel: the world pose of every link frame for given joint
// angles and root pose. Used to place the simulated robot in its start posture and by the
// renderer to draw a posture without a simulation (e.g. the robot beside a graph node).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/robot/robot_model.h"

namespace sg {

// q has one angle per RobotModel::joints entry (radians). Result: one pose per link.
std::vector<Eigen::Isometry3d> forward_kinematics(const RobotModel& robot, const Eigen::VectorXd& q,
                                                  const Eigen::Isometry3d& root_pose);

// Rotation from roll (x), pitch (y), yaw (z), applied in that order: R = Rz(yaw) Ry(pitch)
// Rx(roll).
Eigen::Matrix3d rotation_from_rpy(double roll, double pitch, double yaw);

}  // namespace sg
