// One ODE world holding one robot on one terrain, stepped at a fixed time step. The robot is
// driven by position servos (set_servo_targets) and read through its sensors: joint encoders
// and one FSR per collision shape reporting the normal contact force on it. Several
// Simulations may run on several threads at once; the same seed gives a bit-identical run.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/robot/robot_model.h"
#include "core/sim/condition.h"
#include "core/sim/terrain.h"

namespace sg {

struct SimConfig {
  // The time step, QuickStep's iterations and its successive over-relaxation factor w (ODE's
  // default is 1.3) were chosen together by the convergence study (`sensegraph
  // timestep-study`, docs/simulation.md "Time step and solver"): the cheapest setting whose
  // crawl, graph and physical checks stay within tolerance of dt 0.5 ms, 80 iterations.
  double dt = 0.001;  // s
  int iterations = 20;
  double over_relaxation = 1.3;
  double friction = 1.0;           // reference Coulomb friction robot/ground (rubber pads on a mat)
  double contact_stiffness = 5e4;  // N/m, soft contact (servo horn rubber, FSR pads)
  double contact_damping = 300;    // N s/m
  bool self_collision = false;     // non-adjacent links against each other
  // Beyond these the run has blown up (docs/reliability.md, "Blow-ups"). The height is along
  // the ground plane's normal, above or below it: how far a robot travels along the plane (an
  // unbounded one) is not limited.
  double max_height = 100;         // m
  double max_speed = 50;           // m/s, any body
  double max_angular_speed = 500;  // rad/s, any body
  double max_joint_gap = 0.02;     // m between a hinge's two anchors: beyond it, torn apart
  std::uint64_t seed = 1;          // ODE constraint order, sensor noise, rough terrain
};

// The run cannot continue. Either it blew up (NaN state, a body flying off the ground or
// through it, an impossible speed, a joint torn apart: "simulation blew up at t=..."), or the
// robot, moving as physics says, went faster than the time step can follow (rolling down a
// steep slope: "simulation stopped at t=..."; docs/reliability.md, "Blow-ups").
class SimulationError : public std::runtime_error {
 public:
  enum class Cause { BlowUp, BeyondTheTimeStep };
  SimulationError(double time, const std::string& reason, Cause cause = Cause::BlowUp);
  double time() const { return time_; }
  Cause cause() const { return cause_; }

 private:
  double time_;
  Cause cause_;
};

struct ContactPoint {
  int fsr = -1;              // which FSR (collision shape) touched
  Eigen::Vector3d position;  // world
  Eigen::Vector3d normal;    // from the environment into the robot
  double normal_force = 0;   // N, after the last step
};

class Simulation {
 public:
  // Places the robot in posture q0 with its root link turned by start_rpy (roll, pitch, yaw in
  // radians; on a slope it is also tilted with the ground), just clear of the terrain.
  Simulation(const RobotModel& robot, const Condition& condition, const SimConfig& config,
             const Eigen::VectorXd& q0, const Eigen::Vector3d& start_rpy = Eigen::Vector3d::Zero());
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Servo targets, one per joint (radians); clamped to the joint limits. A vector of another
  // size throws std::invalid_argument (a caller's mistake); a non-finite target throws
  // SimulationError: the run cannot go on sensibly.
  void set_servo_targets(const Eigen::VectorXd& q);
  const Eigen::VectorXd& servo_targets() const;

  // Advances by config().dt; throws SimulationError when the run has blown up (and on every
  // later step when ODE itself failed inside one).
  void step();
  // Steps for `seconds` holding the current servo targets (the settling before a run).
  void settle(double seconds);
  // Servo torques, collision and the ODE step only — no sensor readings or blow-up checks;
  // an ODE internal error is a SimulationError, as in step().
  // For the benchmark that measures what the whole loop costs over bare ODE stepping (the
  // servos stay: without them the robot would collapse onto another contact load).
  void step_physics_only();
  double time() const;
  long step_count() const;

  // Sensors, as of the last step (noise added when the robot's sensor model enables it).
  const Eigen::VectorXd& joint_angles() const;  // encoders, rad
  const Eigen::VectorXd& fsr_forces() const;    // N, one per collision shape
  // Ground truth for metrics and tests.
  const Eigen::VectorXd& true_joint_angles() const;
  // The FSRs' filtered forces before sensor noise (what fsr_forces() reads without it).
  const Eigen::VectorXd& true_fsr_forces() const;
  Eigen::Vector3d center_of_mass() const;
  // The COM where the robot was placed.
  const Eigen::Vector3d& start_center_of_mass() const;
  Eigen::Vector3d center_of_mass_velocity() const;
  // The torso measures read the root link's rotation in the torso frame (torso_frame.h): the
  // root frame itself for a root that follows REP 103 (the built-in robot), turned so that its
  // left axis is the one that lay across the crawl direction (+y) as the motion placed it.
  const Eigen::Matrix3d& torso_frame() const;  // columns: front, left, head, in the root's frame
  // Lateral tilt of the torso: asin of its left axis' vertical component. Defined the same
  // standing or crawling prone, where Euler angles would be near gimbal lock.
  double torso_roll() const;
  // Elevation of the torso's head axis above the horizontal: +90 deg standing, ~0 prone.
  double torso_elevation() const;
  // Vertical component of the torso's front (chest) axis: -1 lying prone, +1 lying on its
  // back, 0 upright or on its side. Roll cannot tell prone from supine (both are level).
  double torso_front_z() const;
  // Direction the robot faces on the ground plane (rad, 0 = +x, counter-clockwise positive):
  // the horizontal direction of the torso's front plus head axis, which points where the
  // robot faces both standing upright and crawling prone, continuously in between.
  double torso_heading() const;
  double total_mass() const;
  std::vector<Eigen::Isometry3d> link_poses() const;  // link frames, world
  const std::vector<ContactPoint>& contacts() const;
  const Terrain& terrain() const;
  const RobotModel& robot() const;
  const SimConfig& config() const;
  const Condition& condition() const;
  // Pushes the root link during the next step only (tests: sliding under low friction).
  void apply_root_force(const Eigen::Vector3d& force);

  // Disturbances (condition push=F@T, obstacle=H@X; issue 16, item 2).
  // The motion's clock starts now (the run loop calls it after settling): push=F@T pushes
  // during the steps from motion time T to T + Condition::kPushSeconds. Before it is called
  // no push happens.
  void start_motion_clock();
  // Seconds since start_motion_clock (negative before it was called).
  double motion_time() const;
  // The world force of the push on the torso during the last step (zero outside it).
  Eigen::Vector3d push_force() const;
  // Whether any robot geom touched the obstacle bar during the last step.
  bool touching_obstacle() const;
  // Each servo's motor torque during the last step, N m: b * (v_d - rate), the hinge motor ODE
  // solved (apply_servos), limited to the stall torque. Not the gravity or contact loads the
  // joint's other constraint rows carry.
  Eigen::VectorXd servo_torques() const;
  // Hash of every body's position, orientation and velocity bits (determinism checks).
  std::uint64_t state_hash() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sg
