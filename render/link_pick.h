// Which link of the robot a ray (a mouse click's, camera.h pixel_ray) meets first: the ray is
// cast against every collision shape (boxes, spheres, capped cylinders — what the renderer
// draws) in its posture. Plain geometry, no GL, so the viewport's picking is unit-tested.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/robot/robot_model.h"
#include "render/camera.h"

namespace sg {

// Where the ray enters the shape (its distance along the ray, >= 0; 0 when the ray starts
// inside), or nullopt when it misses. shape_pose: the shape's centre in the world
// (shape_bounds.h shape_world_pose).
std::optional<double> ray_enters_shape(const Ray& ray, const CollisionShape& shape,
                                       const Eigen::Isometry3d& shape_pose);

struct LinkHit {
  int link = -1;                                    // index into RobotModel::links
  int shape = -1;                                   // index into that link's shapes
  double distance = 0;                              // along the ray, m
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // where it enters, world
};

// The nearest shape the ray meets, with the robot's links at link_poses (one per link).
std::optional<LinkHit> pick_link(const RobotModel& robot,
                                 const std::vector<Eigen::Isometry3d>& link_poses, const Ray& ray);

}  // namespace sg
