// Cameras that frame the robot: a named view (camera.h presets) aimed at a point of the
// robot, usually its centre of mass, far enough back to show all of it.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/robot/robot_model.h"
#include "render/camera.h"

namespace sg {

OrbitCamera camera_on_robot(CameraPreset preset, const RobotModel& robot,
                            const std::vector<Eigen::Isometry3d>& link_poses,
                            const Eigen::Vector3d& target, int width, int height);

// The centre of the box around the robot's shapes: a target that centres the robot in the
// image (the centre of mass sits low in a crouch).
Eigen::Vector3d robot_box_center(const RobotModel& robot,
                                 const std::vector<Eigen::Isometry3d>& link_poses);

}  // namespace sg
