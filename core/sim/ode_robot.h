// The robot's bodies, hinges and geoms in an ODE world, built from a RobotModel: one body per
// link (at its centre of mass, oriented like the link frame), one hinge per joint created in
// the zero posture (a hinge's zero angle is the pose when its axis is set), one geom per
// collision shape, each geom tagged with its FSR index. A mesh shape is an ODE trimesh (its
// triangle data owned here: it must outlive the geom, which the space destroys).
#pragma once

#include <ode/ode.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "core/robot/robot_model.h"

namespace sg {

struct OdeRobot {
  std::vector<dBodyID> bodies;             // per link
  std::vector<dJointID> hinges;            // per joint
  std::vector<dJointID> gearbox_friction;  // one angular motor per joint with friction
  std::vector<dGeomID> geoms;  // per FSR (collision shape), in RobotModel::fsr_names() order
  std::vector<int> geom_link;  // link of each geom
  std::vector<Eigen::Vector3d> link_com;  // centre of mass in the link frame
  double total_mass = 0;
  struct TriMeshData;  // ODE's trimesh data and the arrays it points into
  std::vector<std::shared_ptr<TriMeshData>> trimeshes;

  void build(dWorldID world, dSpaceID space, const RobotModel& robot, double mass_scale);
  // Moves every body to the given link-frame poses, with zero velocity.
  void place(const std::vector<Eigen::Isometry3d>& link_poses);
  Eigen::Isometry3d link_pose(int link) const;
  double hinge_angle(int joint) const;
  double hinge_rate(int joint) const;
};

Eigen::Vector3d to_eigen(const dReal* v);
Eigen::Matrix3d rotation_to_eigen(const dReal* r);  // ODE 3x4 row-major rotation

}  // namespace sg
