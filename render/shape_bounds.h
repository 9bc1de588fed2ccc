// Where the robot's collision shapes are in the world: the lowest point (to stand a posture on
// the ground), and points that enclose every shape (to frame it with the camera).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/robot/robot_model.h"

namespace sg {

// The lowest world z of a shape at link pose `link_pose` (exact for boxes, spheres and
// cylinders).
double lowest_point_z(const CollisionShape& shape, const Eigen::Isometry3d& link_pose);
double lowest_point_z(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& link_poses);

// The 8 corners of each shape's bounding box (in its own frame), in world coordinates: the
// convex hull of these encloses the robot.
std::vector<Eigen::Vector3d> shape_corner_points(const RobotModel& robot,
                                                 const std::vector<Eigen::Isometry3d>& link_poses);

// How far a ray from `from` (world) along the unit `direction` goes before it has left the
// bounding box (in its own frame) of each of the link's shapes that contains `from`: where the
// ray leaves the link's body, for the shapes it starts in; 0 when it starts in none.
double exit_distance(const RobotLink& link, const Eigen::Isometry3d& link_pose,
                     const Eigen::Vector3d& from, const Eigen::Vector3d& direction);

// The world pose of a shape's centre.
Eigen::Isometry3d shape_world_pose(const CollisionShape& shape, const Eigen::Isometry3d& link_pose);

}  // namespace sg
