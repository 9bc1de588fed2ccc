// The robot as plain data: links with mass and collision shapes, revolute joints with limits,
// servo parameters and the sensor model. Built from a URDF (robot_loader.h) plus a side file
// for what URDF lacks (robot_side_file.h). Everything else — the ODE builder, kinematics,
// the renderer, the key-frame editor — reads this one description.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "core/robot/mesh_file.h"
#include "keyframes/motion.h"

namespace sg {

struct CollisionShape {
  enum class Kind { Box, Sphere, Cylinder, Mesh };
  Kind kind = Kind::Box;
  // Box: full extents x y z. Sphere: radius in x. Cylinder: radius in x, length (along z) in z.
  // Mesh: the extents of the triangles' bounding box.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  // Mesh: the triangles in the shape's frame (<mesh scale> applied), shared by the copies of a
  // model; the mass and inertia are the link's <inertial>, never computed from the mesh.
  std::shared_ptr<const TriangleMesh> mesh;
  std::string mesh_file;  // Mesh: the file it was read from (after package:// resolution)
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  std::string name;  // also the name of the FSR that covers this shape
};

struct RobotLink {
  std::string name;
  double mass = 0;                                        // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          // centre of mass in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();  // about com, axes of the link frame
  std::vector<CollisionShape> shapes;
  // What the renderer draws (the URDF's <visual> geometry, e.g. finer meshes): never simulated.
  // The loader fills it with the collision shapes of a part that has no usable <visual>; empty
  // (a model built by hand): the renderer draws `shapes`.
  std::vector<CollisionShape> visuals;
  int parent_joint = -1;  // index into RobotModel::joints; -1 for the root link
};

// Position servo of a hobby-servo kind: a P controller on the angle error driving a DC motor
// through a gearbox. Modelled as an explicit torque kp * error - kd * rate, limited by the
// motor's torque-speed line (max_torque at rest, nothing at max_speed), plus the gearbox's
// Coulomb friction, which ODE applies implicitly (a zero-velocity hinge motor with that force
// limit). Force-based rather than ODE's velocity motors: with four limbs on the ground the
// constraint system is near-singular and stiff velocity motors made QuickStep creep (see
// docs/simulation.md).
struct ServoParams {
  double kp = 30.0;  // N m / rad
  // Integral gain of a PID servo (the paper's "motor's PID controllers", Sec. II-B), N m /
  // (rad s); 0: the P servo. The integral's torque is clamped to +-max_torque and it stops
  // integrating while the drive saturates in the error's direction (anti-windup).
  double ki = 0.0;
  double kd = 0.01;        // N m s / rad (explicit: keep kd * dt / I below 2 for the lightest link)
  double friction = 0.05;  // N m, gearbox
  double max_torque = 1.5;  // N m, stall torque
  double max_speed = 6.0;   // rad/s, no-load speed
};

// Viscous damping of a servo, N m s / rad: the motor's back-EMF (stall torque over no-load
// speed) plus any extra kd.
inline double servo_damping(const ServoParams& s) {
  return s.max_torque / s.max_speed + s.kd;
}

struct RobotJoint {
  std::string name;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame in the parent frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, in the child frame
  double lower = 0, upper = 0;                               // rad
  bool limited = true;                                       // false for URDF "continuous"
  ServoParams servo;
};

// Sensor error standard deviations. The graph normalises states by 3 sigma (paper Sec. II-A);
// noise_enabled adds Gaussian noise of these sigmas to the readings (off by default, like
// the paper's simulator).
struct SensorModel {
  double encoder_sigma = 0.0175;  // rad
  double fsr_sigma = 0.5;         // N
  // FSR readings are low-passed with this time constant (s): a force-sensing resistor and
  // its read-out (voltage divider, RC anti-aliasing filter before the ADC) do not follow the
  // millisecond impact spikes of a rigid-body contact solver. 0 = raw contact forces.
  double fsr_time_constant = 0.01;
  bool noise_enabled = false;
};

struct RobotModel {
  std::string name;
  std::string source_file;
  std::string side_file;  // the side file applied; empty: the stated defaults (docs/robot.md)
  std::vector<RobotLink> links;    // links[0] is the root
  std::vector<RobotJoint> joints;  // actuated joints, in URDF document order
  SensorModel sensors;
  std::vector<std::string> warnings;  // things the loader assumed (printed by `inspect`)

  double total_mass() const;
  int joint_index(const std::string& name) const;  // -1 if absent
  int link_index(const std::string& name) const;   // -1 if absent
  // The joint limits in the form the key-frame library validates against.
  std::vector<JointLimit> joint_limits() const;
  std::vector<std::string> joint_names() const;
  // Names of the FSRs, one per collision shape, in link order then shape order.
  std::vector<std::string> fsr_names() const;
  int fsr_count() const;
};

}  // namespace sg
