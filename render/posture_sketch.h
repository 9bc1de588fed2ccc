// Stand-in posture pictures for Fig. 3 until the OpenGL thumbnails of render/posture_image are
// integrated: PNGs drawn with cairo from a node's joint angles alone.
//
// stick_figure_postures: the robot's skeleton by forward kinematics (core/robot/kinematics.h), seen
//   from its left side, left limbs blue and right limbs red, the torso placed in root_rpy (the
//   recording's start orientation, GraphMetadata::start_rpy: nodes do not store the torso's).
// joint_angle_postures: a bar per joint angle, for graphs whose joints the robot model lacks.
//
// Both write dir/posture_<id>.png (atomically, every time they are asked: a picture left by an
// earlier run may show another graph's node) and return that path; dir must exist.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/robot/robot_model.h"
#include "render/posture_provider.h"

namespace sg {

inline constexpr int kPostureSketchPixels = 160;  // square

// Throws std::invalid_argument unless the robot has every joint in joint_names (the graph's).
PostureProvider stick_figure_postures(const RobotModel& robot,
                                      const std::vector<std::string>& joint_names,
                                      const Eigen::Vector3d& root_rpy, const std::string& dir);

PostureProvider joint_angle_postures(const std::vector<std::string>& joint_names,
                                     const std::string& dir);

// Stick figures when the robot has the graph's joints, joint-angle bars otherwise.
PostureProvider posture_sketches(const MotionGraph& graph, const RobotModel& robot,
                                 const std::string& dir);

}  // namespace sg
