#include "core/sim/simulation.h"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "core/robot/kinematics.h"
#include "core/sim/ode_robot.h"
#include "core/sim/ode_runtime.h"
#include "core/sim/ode_terrain.h"
#include "core/sim/sensor_readout.h"
#include "core/sim/torso_frame.h"

namespace sg {

SimulationError::SimulationError(double time, const std::string& reason, Cause cause)
    : std::runtime_error(std::string(cause == Cause::BlowUp ? "simulation blew up at t="
                                                            : "simulation stopped at t=") +
                         std::to_string(time) + " s: " + reason),
      time_(time),
      cause_(cause) {}

namespace {

constexpr int kMaxContactsPerPair = 4;
// Contact joints per step: at least this many, and room for every collision shape to touch a
// few tiles of rough terrain at once with kMaxContactsPerPair points each, so that a robot with
// many shapes does not silently lose contacts (and fall through the floor).
constexpr size_t kMinContacts = 1024;
constexpr size_t kContactsPerShape = 4 * kMaxContactsPerPair;

}  // namespace

struct Simulation::Impl {
  // A contact joint this step, with the feedback ODE fills during the step. (Not in the
  // anonymous namespace: a member of a type with linkage may not use one; GCC says so when the
  // file is compiled inside a unity build.)
  struct ActiveContact {
    int fsr;
    int link;
    Eigen::Vector3d position;
    Eigen::Vector3d normal;  // from the environment into the robot
  };

  const RobotModel& robot;
  Condition condition;
  SimConfig config;
  Terrain terrain;

  dWorldID world = nullptr;
  dSpaceID robot_space = nullptr;
  dJointGroupID contact_group = nullptr;
  dThreadingImplementationID threading = nullptr;
  // ODE raised an internal error inside a step: its threading implementation still holds the
  // interrupted step's jobs and asserts (aborting the process) if freed, so it is left
  // allocated, a few kilobytes per failed run (LSan suppression: tests/core/ode_failed_step.supp).
  bool ode_failed = false;
  OdeRobot body;
  OdeTerrain ground;  // the plane and the tiles: geoms of no space and no body

  std::uint32_t ode_random = 0;
  std::mt19937_64 sensor_rng;
  double time = 0;
  long steps = 0;
  double mu = 1.0;

  Eigen::VectorXd targets, angles, true_angles, forces, raw_forces, filtered_forces;
  Eigen::VectorXd servo_integral;  // rad s per joint: the PID servos' integral of the error
  std::vector<ActiveContact> active;
  std::vector<dJointFeedback> feedback;
  size_t max_contacts = kMinContacts;
  std::vector<ContactPoint> contact_points;
  Eigen::Vector3d start_com = Eigen::Vector3d::Zero();
  // The torso's front, left and head axes in the root's frame (torso_frame.h).
  Eigen::Matrix3d torso_frame = Eigen::Matrix3d::Identity();
  // Disturbances: the motion clock's first step (-1: not started), the push's steps, whether
  // the bar was touched in the last step, the hinge motors' target rates v_d.
  long motion_start_step = -1;
  long push_first_step = 0, push_steps = 0;
  Eigen::Vector3d push = Eigen::Vector3d::Zero();
  bool obstacle_touched = false;
  Eigen::VectorXd motor_rates;

  Impl(const RobotModel& r, const Condition& c, const SimConfig& cfg)
      : robot(r),
        condition(c),
        config(cfg),
        terrain(make_terrain(c, cfg.seed)),
        sensor_rng(cfg.seed ^ 0x5eed5eedULL) {}

  ~Impl() {
    if (contact_group) dJointGroupDestroy(contact_group);
    if (robot_space) dSpaceDestroy(robot_space);
    if (world) dWorldDestroy(world);
    if (threading && !ode_failed) dThreadingFreeImplementation(threading);
  }

  void create_world() {
    ensure_ode_ready_for_this_thread();
    world = dWorldCreate();
    // Each world gets its own self-threaded implementation: ODE's default shared one is not
    // safe when worlds step on several threads (STACK.md).
    threading = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading),
                                         threading);
    dWorldSetGravity(world, 0, 0, -9.81);
    dWorldSetQuickStepNumIterations(world, config.iterations);
    dWorldSetQuickStepW(world, config.over_relaxation);
    dWorldSetERP(world, 0.2);
    dWorldSetCFM(world, 1e-6);
    dWorldSetContactSurfaceLayer(world, 0.0005);
    robot_space = dSimpleSpaceCreate(nullptr);
    contact_group = dJointGroupCreate(0);
    mu = config.friction * condition.friction_scale;

    ground.build(terrain);
    body.build(world, robot_space, robot, condition.mass_scale);
    // Fixed for the world's life: contact joints point into this vector during a step.
    max_contacts = std::max(kMinContacts, kContactsPerShape * body.geoms.size());
    feedback.resize(max_contacts);
    active.reserve(max_contacts);
  }

  // Is any robot geom touching the environment?
  bool touches_environment() {
    bool touching = false;
    for_each_terrain_pair([&](dGeomID a, dGeomID b) {
      dContactGeom c;
      if (dCollide(a, b, 1, &c, sizeof(dContactGeom)) > 0) touching = true;
    });
    return touching;
  }

  // Every (robot geom, terrain geom) pair whose bounding boxes overlap, robot geoms in FSR
  // order, each one's terrain geoms in OdeTerrain's order.
  template <typename Visit>
  void for_each_terrain_pair(Visit&& visit) {
    for (dGeomID g : body.geoms) {
      dReal aabb[6];
      dGeomGetAABB(g, aabb);
      ground.for_each_near(aabb, [&](dGeomID e) { visit(g, e); });
    }
  }

  void place(const Eigen::VectorXd& q0, const Eigen::Vector3d& rpy) {
    Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
    // On a slope the robot starts lying along the ground: tilt it with the surface.
    root.linear() =
        rotation_from_rpy(0, -terrain.slope_rad, 0) * rotation_from_rpy(rpy.x(), rpy.y(), rpy.z());
    std::vector<Eigen::Isometry3d> poses = forward_kinematics(robot, q0, root);
    body.place(poses);
    // Lowest point of the robot at z = 0, then up in 1 mm steps until nothing touches.
    double min_z = INFINITY;
    for (dGeomID g : body.geoms) {
      dReal aabb[6];
      dGeomGetAABB(g, aabb);
      min_z = std::min(min_z, static_cast<double>(aabb[4]));
    }
    double lift = std::isfinite(min_z) ? -min_z : 0.0;
    for (int i = 0; i < 1000; ++i) {
      for (Eigen::Isometry3d& p : poses) p.translation().z() += (i == 0 ? lift : 0.001);
      body.place(poses);
      if (!touches_environment()) break;
    }
    // One more millimetre of clearance so the first step starts without penetration.
    for (Eigen::Isometry3d& p : poses) p.translation().z() += 0.001;
    body.place(poses);
  }

  static void near_callback(void* data, dGeomID a, dGeomID b) {
    static_cast<Impl*>(data)->collide(a, b);
  }

  void collide(dGeomID a, dGeomID b) {
    // Robot geoms carry their FSR index + 1 as data; the environment's carry nothing.
    if (!dGeomGetData(a)) std::swap(a, b);
    const intptr_t tag = reinterpret_cast<intptr_t>(dGeomGetData(a));
    if (tag == 0) return;
    if (dGeomGetData(b) != nullptr) {  // self-collision
      dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
      if (ba == bb || dAreConnected(ba, bb)) return;
    }
    dContactGeom cg[kMaxContactsPerPair];
    const int n = dCollide(a, b, kMaxContactsPerPair, cg, sizeof(dContactGeom));
    for (int i = 0; i < n && active.size() < max_contacts; ++i) {
      dContact c;
      std::memset(&c, 0, sizeof(c));
      c.geom = cg[i];
      c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c.surface.mu = mu;
      // Contact stiffness k and damping c as ODE's ERP and CFM for this time step.
      const double h = config.dt, k = config.contact_stiffness, d = config.contact_damping;
      c.surface.soft_erp = h * k / (h * k + d);
      c.surface.soft_cfm = 1.0 / (h * k + d);
      dJointID j = dJointCreateContact(world, contact_group, &c);
      dJointAttach(j, dGeomGetBody(a), dGeomGetBody(b));
      dJointSetFeedback(j, &feedback[active.size()]);
      if (ground.is_obstacle(b)) obstacle_touched = true;
      const int fsr = static_cast<int>(tag - 1);
      active.push_back({fsr, body.geom_link[fsr], to_eigen(cg[i].pos), to_eigen(cg[i].normal)});
    }
  }

  void apply_servos() {
    for (size_t j = 0; j < robot.joints.size(); ++j) {
      const ServoParams& s = robot.joints[j].servo;
      const int i = static_cast<int>(j);
      // A PWM-driven DC motor behind a P controller: duty u = kp * error / stall torque,
      // saturated at +-1, and the motor torque max_torque * u - b * rate, where the back-EMF
      // b = max_torque / max_speed (plus kd) damps the joint at every speed, not only at the
      // torque-speed limit. Written as b * (v_d - rate) with v_d = max_torque * u / b, this is
      // exactly ODE's hinge motor aiming at v_d with constraint softness CFM = 1 / b: ODE
      // solves it implicitly, so the heavy damping stays stable on the lightest link at 1 ms.
      // The force limit is the stall torque (the driver's current limit).
      const double b = servo_damping(s);
      const double error = targets[j] - body.hinge_angle(i);
      double drive = s.kp * error;
      if (s.ki > 0.0) {
        // PID: the integral holds a static load without a standing error. Anti-windup: it
        // never asks for more than the stall torque, and it does not grow while the drive is
        // saturated in the error's direction.
        double& integral = servo_integral[i];
        const bool saturated = std::abs(drive + s.ki * integral) >= s.max_torque &&
                               (drive + s.ki * integral) * error > 0.0;
        if (!saturated) integral += error * config.dt;
        integral = std::clamp(integral, -s.max_torque / s.ki, s.max_torque / s.ki);
        drive += s.ki * integral;
      }
      const double u = std::clamp(drive / s.max_torque, -1.0, 1.0);
      const dJointID h = body.hinges[j];
      motor_rates[i] = s.max_torque * u / b;
      dJointSetHingeParam(h, dParamVel, motor_rates[i]);
      dJointSetHingeParam(h, dParamFMax, s.max_torque);
    }
  }

  void read_sensors() {
    for (size_t j = 0; j < robot.joints.size(); ++j)
      true_angles[j] = body.hinge_angle(static_cast<int>(j));
    raw_forces.setZero();
    contact_points.clear();
    for (size_t i = 0; i < active.size(); ++i) {
      const ActiveContact& c = active[i];
      // feedback f1 is the force on body 1, the robot's body; its component along the
      // normal (environment -> robot) is what a pressure sensor on that surface feels.
      const double fn = std::max(0.0, to_eigen(feedback[i].f1).dot(c.normal));
      raw_forces[c.fsr] += fn;
      contact_points.push_back({c.fsr, c.position, c.normal, fn});
    }
    // The FSR's first-order response (robot_model.h: SensorModel::fsr_time_constant).
    const double tau = robot.sensors.fsr_time_constant;
    if (tau > 0) {
      filtered_forces += (1.0 - std::exp(-config.dt / tau)) * (raw_forces - filtered_forces);
    } else {
      filtered_forces = raw_forces;
    }
    forces = filtered_forces;
    angles = true_angles;
    if (condition.sensor_noise) {
      read_real_sensors(*condition.sensor_noise);
    } else if (robot.sensors.noise_enabled) {
      std::normal_distribution<double> unit(0.0, 1.0);
      for (Eigen::Index j = 0; j < angles.size(); ++j)
        angles[j] += robot.sensors.encoder_sigma * unit(sensor_rng);
      for (Eigen::Index f = 0; f < forces.size(); ++f)
        forces[f] = std::max(0.0, forces[f] + robot.sensors.fsr_sigma * unit(sensor_rng));
    }
  }

  // Condition sensor_noise=S (issue 16, item 3; docs/interpretation.md "Real sensor noise"):
  // the encoder senses the true angle with Gaussian noise of S stated sigmas and reports the
  // nearest of its 4096 steps; the FSR reads the filtered force with noise of S stated sigmas
  // (never below 0). The servos' own loop runs on the true angle, as before. S = 0 draws
  // nothing: quantisation alone.
  void read_real_sensors(double scale) {
    std::normal_distribution<double> unit(0.0, 1.0);
    const double encoder_sigma = scale * robot.sensors.encoder_sigma;
    const double fsr_sigma = scale * robot.sensors.fsr_sigma;
    for (Eigen::Index j = 0; j < angles.size(); ++j) {
      const double sensed = scale > 0 ? angles[j] + encoder_sigma * unit(sensor_rng) : angles[j];
      angles[j] = quantise_encoder(sensed);
    }
    if (scale > 0)
      for (Eigen::Index f = 0; f < forces.size(); ++f)
        forces[f] = std::max(0.0, forces[f] + fsr_sigma * unit(sensor_rng));
  }

  // The blow-up detectors (docs/reliability.md, "Blow-ups"). The ground is an unbounded plane
  // (rough terrain's tiles lie on it), so how far a robot travels along it is not one of them:
  // a robot sliding down a slope is physics. A body far above or below the plane, a NaN, an
  // impossible speed or a torn joint is not.
  void check_sanity() {
    for (size_t i = 0; i < body.bodies.size(); ++i) {
      const Eigen::Vector3d p = to_eigen(dBodyGetPosition(body.bodies[i]));
      const Eigen::Vector3d v = to_eigen(dBodyGetLinearVel(body.bodies[i]));
      const Eigen::Vector3d w = to_eigen(dBodyGetAngularVel(body.bodies[i]));
      const std::string& name = robot.links[i].name;
      if (!p.allFinite() || !v.allFinite() || !w.allFinite())
        throw SimulationError(time, "non-finite state of link '" + name + "'");
      const double height = terrain.plane_normal.dot(p);  // the plane passes through the origin
      if (height > config.max_height)
        throw SimulationError(
            time, "link '" + name + "' flew " + std::to_string(height) + " m away from the ground");
      if (height < -config.max_height)
        throw SimulationError(
            time, "link '" + name + "' fell " + std::to_string(-height) + " m through the ground");
      if (v.norm() > config.max_speed || w.norm() > config.max_angular_speed)
        throw too_fast(name, v.norm(), w.norm());
    }
    for (size_t j = 0; j < body.hinges.size(); ++j) {
      dVector3 a1, a2;
      dJointGetHingeAnchor(body.hinges[j], a1);
      dJointGetHingeAnchor2(body.hinges[j], a2);
      const double gap = (to_eigen(a1) - to_eigen(a2)).norm();
      if (!(gap <= config.max_joint_gap))
        throw SimulationError(time, "joint '" + robot.joints[j].name + "' torn apart (" +
                                        std::to_string(gap * 1000) + " mm between its anchors)");
    }
  }

  // Swaps this world's ODE random state in for the step and the caller's back in after it,
  // also when the step throws.
  struct OwnRandomState {
    std::uint32_t& own;
    std::uint32_t saved = ode_random_state();
    explicit OwnRandomState(std::uint32_t& state) : own(state) { set_ode_random_state(own); }
    ~OwnRandomState() {
      own = ode_random_state();
      set_ode_random_state(saved);
    }
  };

  // The robot's kinetic energy, translation and rotation of every body (J).
  double kinetic_energy() const {
    double e = 0;
    for (dBodyID b : body.bodies) {
      dMass mass;
      dBodyGetMass(b, &mass);
      const Eigen::Vector3d v = to_eigen(dBodyGetLinearVel(b));
      const Eigen::Vector3d w = to_eigen(dBodyGetAngularVel(b));
      const Eigen::Matrix3d r = rotation_to_eigen(dBodyGetRotation(b));
      const Eigen::Matrix3d inertia = r * rotation_to_eigen(mass.I) * r.transpose();
      e += 0.5 * mass.mass * v.squaredNorm() + 0.5 * w.dot(inertia * w);
    }
    return e;
  }

  // A body beyond the speed limits (50 m/s, 500 rad/s: 5 cm or 0.5 rad per 1 ms step, past
  // which collisions and the rotation update are no longer resolved). When the robot's kinetic
  // energy is no more than its fall since the start gives it (plus that of moving at
  // kMotorSpeed, more than its servos can add), it got there by physics: rolling or sliding
  // down a slope, which an unbounded slope lets go on until no time step follows it. Otherwise
  // energy came from nowhere: a blow-up.
  SimulationError too_fast(const std::string& link, double speed, double angular_speed) const {
    constexpr double kGravity = 9.81, kMotorSpeed = 5.0;  // m/s^2, m/s
    const double mass = body.total_mass;
    const double fall = std::max(0.0, start_com.z() - com().z());
    const double energy = kinetic_energy();
    const double explained = mass * kGravity * fall + 0.5 * mass * kMotorSpeed * kMotorSpeed;
    const std::string state = std::to_string(speed) + " m/s, " + std::to_string(angular_speed) +
                              " rad/s; the robot's centre of mass at " +
                              std::to_string(weighted_mean(dBodyGetLinearVel).norm()) + " m/s";
    if (energy <= explained) {
      return SimulationError(
          time,
          "the robot is rolling or sliding down the terrain faster than the time step can "
          "follow: link '" +
              link + "' at " + state + ", " + std::to_string(fall) +
              " m below its start (its kinetic energy, " + std::to_string(energy) +
              " J, is what that fall gives: not a blow-up)",
          SimulationError::Cause::BeyondTheTimeStep);
    }
    return SimulationError(time, "link '" + link + "' moves at an impossible speed (" + state +
                                     "; kinetic energy " + std::to_string(energy) +
                                     " J, more than falling " + std::to_string(fall) + " m gives)");
  }

  // Servo torques, collision and the ODE step: what `step` and `step_physics_only` share,
  // with its error handling. Contact joints are left for the caller to read and empty.
  void step_physics() {
    if (ode_failed)
      throw SimulationError(time, "ODE failed in an earlier step: this world cannot go on");
    apply_servos();
    apply_push();
    active.clear();
    obstacle_touched = false;
    try {
      // The whole step (collision included) draws from this world's own ODE random state.
      const OwnRandomState random(ode_random);
      for_each_terrain_pair([this](dGeomID a, dGeomID b) { collide(a, b); });
      if (config.self_collision) dSpaceCollide(robot_space, this, &near_callback);
      dWorldQuickStep(world, config.dt);
    } catch (const OdeInternalError& e) {
      ode_failed = true;
      dJointGroupEmpty(contact_group);
      throw SimulationError(time + config.dt,
                            std::string("ODE failed inside the step (a non-finite "
                                        "or singular state): ") +
                                e.what());
    }
  }

  // push=F@T: the force on the torso during the steps [T, T + kPushSeconds) of motion time
  // (whole steps, so a push lasts exactly kPushSeconds / dt steps).
  void apply_push() {
    push.setZero();
    if (!condition.push || motion_start_step < 0) return;
    const long k = steps - motion_start_step;
    if (k < push_first_step || k >= push_first_step + push_steps) return;
    const double f = condition.push->force_n;
    switch (condition.push->direction) {
      case Condition::PushDirection::Back:
        push = Eigen::Vector3d(-f, 0, 0);
        break;
      case Condition::PushDirection::Left:
        push = Eigen::Vector3d(0, f, 0);
        break;
      case Condition::PushDirection::Right:
        push = Eigen::Vector3d(0, -f, 0);
        break;
    }
    dBodyAddForce(body.bodies[0], push.x(), push.y(), push.z());
  }

  // obstacle=H@X: the bar, once the robot stands where it starts (X counts from its COM).
  void add_obstacle() {
    if (!condition.obstacle) return;
    const TerrainBox bar = obstacle_bar(*condition.obstacle, terrain, start_com);
    terrain.obstacles.push_back(bar);
    ground.add_obstacle(bar);
    for (dGeomID g : body.geoms) {
      dContactGeom c;
      if (dCollide(g, ground.obstacle(ground.obstacle_count() - 1), 1, &c, sizeof c) > 0)
        throw std::invalid_argument("condition " + condition.to_string() +
                                    ": the obstacle bar overlaps the robot where it starts; put "
                                    "it further ahead");
    }
  }

  void step() {
    step_physics();
    read_sensors();
    dJointGroupEmpty(contact_group);
    time += config.dt;
    ++steps;
    check_sanity();
  }

  void step_physics_only() {
    step_physics();
    dJointGroupEmpty(contact_group);
    time += config.dt;
    ++steps;
  }

  // The bodies' mass-weighted mean of a per-body vector (position: the centre of mass;
  // velocity: its velocity).
  Eigen::Vector3d weighted_mean(const dReal* (*of)(dBodyID)) const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double m = 0;
    for (dBodyID b : body.bodies) {
      dMass mass;
      dBodyGetMass(b, &mass);
      sum += mass.mass * to_eigen(of(b));
      m += mass.mass;
    }
    return sum / m;
  }

  Eigen::Vector3d com() const { return weighted_mean(dBodyGetPosition); }
  Eigen::Matrix3d torso_axes() const;
};

Simulation::Simulation(const RobotModel& robot, const Condition& condition, const SimConfig& config,
                       const Eigen::VectorXd& q0, const Eigen::Vector3d& start_rpy)
    : impl_(std::make_unique<Impl>(robot, condition, config)) {
  Impl& s = *impl_;
  const size_t n = robot.joints.size();
  if (static_cast<size_t>(q0.size()) != n)
    throw std::invalid_argument("initial posture has " + std::to_string(q0.size()) +
                                " angles, robot has " + std::to_string(n) + " joints");
  s.ode_random = static_cast<std::uint32_t>(config.seed * 2654435761ULL);
  s.create_world();
  s.targets = Eigen::VectorXd::Zero(n);
  s.servo_integral = Eigen::VectorXd::Zero(n);
  s.angles = s.true_angles = Eigen::VectorXd::Zero(n);
  s.forces = s.raw_forces = s.filtered_forces = Eigen::VectorXd::Zero(robot.fsr_count());
  s.motor_rates = Eigen::VectorXd::Zero(n);
  s.push_steps = std::lround(Condition::kPushSeconds / config.dt);
  if (condition.push) s.push_first_step = std::lround(condition.push->start_s / config.dt);
  s.place(q0, start_rpy);
  s.torso_frame =
      torso_frame_from_start(rotation_from_rpy(start_rpy.x(), start_rpy.y(), start_rpy.z()));
  s.start_com = s.com();
  s.add_obstacle();
  set_servo_targets(q0);
  s.read_sensors();
}

Simulation::~Simulation() = default;

void Simulation::set_servo_targets(const Eigen::VectorXd& q) {
  Impl& s = *impl_;
  // A vector of another robot (or of another motion's joints) would be read past its end.
  if (static_cast<size_t>(q.size()) != s.robot.joints.size())
    throw std::invalid_argument("servo targets: " + std::to_string(q.size()) +
                                " angles given, the robot has " +
                                std::to_string(s.robot.joints.size()) + " joints");
  for (size_t j = 0; j < s.robot.joints.size(); ++j) {
    const RobotJoint& joint = s.robot.joints[j];
    const double v = q[j];
    // A NaN target would reach ODE's motors and its state; the run ends here instead.
    if (!std::isfinite(v))
      throw SimulationError(s.time, "servo target of joint '" + joint.name + "' is not finite");
    s.targets[j] = joint.limited ? std::clamp(v, joint.lower, joint.upper) : v;
  }
}

const Eigen::VectorXd& Simulation::servo_targets() const {
  return impl_->targets;
}
void Simulation::step() {
  impl_->step();
}

void Simulation::settle(double seconds) {
  const long n = std::lround(seconds / impl_->config.dt);
  for (long i = 0; i < n; ++i) impl_->step();
}

void Simulation::step_physics_only() {
  impl_->step_physics_only();
}
const Eigen::Vector3d& Simulation::start_center_of_mass() const {
  return impl_->start_com;
}
double Simulation::time() const {
  return impl_->time;
}
long Simulation::step_count() const {
  return impl_->steps;
}
const Eigen::VectorXd& Simulation::joint_angles() const {
  return impl_->angles;
}
const Eigen::VectorXd& Simulation::fsr_forces() const {
  return impl_->forces;
}
const Eigen::VectorXd& Simulation::true_joint_angles() const {
  return impl_->true_angles;
}
const Eigen::VectorXd& Simulation::true_fsr_forces() const {
  return impl_->filtered_forces;
}
Eigen::Vector3d Simulation::center_of_mass() const {
  return impl_->com();
}

Eigen::Vector3d Simulation::center_of_mass_velocity() const {
  return impl_->weighted_mean(dBodyGetLinearVel);
}

// The root body's rotation with its columns read as the torso's front, left and head axes.
Eigen::Matrix3d Simulation::Impl::torso_axes() const {
  return rotation_to_eigen(dBodyGetRotation(body.bodies[0])) * torso_frame;
}

const Eigen::Matrix3d& Simulation::torso_frame() const {
  return impl_->torso_frame;
}

double Simulation::torso_roll() const {
  const Eigen::Matrix3d r = impl_->torso_axes();
  return std::asin(std::clamp(r(2, 1), -1.0, 1.0));
}

double Simulation::torso_elevation() const {
  const Eigen::Matrix3d r = impl_->torso_axes();
  return std::asin(std::clamp(r(2, 2), -1.0, 1.0));
}

double Simulation::torso_front_z() const {
  return impl_->torso_axes()(2, 0);
}

double Simulation::torso_heading() const {
  const Eigen::Matrix3d r = impl_->torso_axes();
  // Front plus head axis: horizontal and forward both standing and prone, and continuous in
  // between.
  const Eigen::Vector3d axis = r.col(0) + r.col(2);
  return std::atan2(axis.y(), axis.x());
}

double Simulation::total_mass() const {
  return impl_->body.total_mass;
}

std::vector<Eigen::Isometry3d> Simulation::link_poses() const {
  std::vector<Eigen::Isometry3d> out;
  out.reserve(impl_->body.bodies.size());
  for (size_t i = 0; i < impl_->body.bodies.size(); ++i)
    out.push_back(impl_->body.link_pose(static_cast<int>(i)));
  return out;
}

const std::vector<ContactPoint>& Simulation::contacts() const {
  return impl_->contact_points;
}
const Terrain& Simulation::terrain() const {
  return impl_->terrain;
}
const RobotModel& Simulation::robot() const {
  return impl_->robot;
}
const SimConfig& Simulation::config() const {
  return impl_->config;
}
const Condition& Simulation::condition() const {
  return impl_->condition;
}

void Simulation::apply_root_force(const Eigen::Vector3d& f) {
  dBodyAddForce(impl_->body.bodies[0], f.x(), f.y(), f.z());
}

void Simulation::start_motion_clock() {
  impl_->motion_start_step = impl_->steps;
}

double Simulation::motion_time() const {
  if (impl_->motion_start_step < 0) return -1;
  return static_cast<double>(impl_->steps - impl_->motion_start_step) * impl_->config.dt;
}

Eigen::Vector3d Simulation::push_force() const {
  return impl_->push;
}

bool Simulation::touching_obstacle() const {
  return impl_->obstacle_touched;
}

Eigen::VectorXd Simulation::servo_torques() const {
  const Impl& s = *impl_;
  Eigen::VectorXd tau(static_cast<Eigen::Index>(s.robot.joints.size()));
  for (size_t j = 0; j < s.robot.joints.size(); ++j) {
    const ServoParams& p = s.robot.joints[j].servo;
    const int i = static_cast<int>(j);
    // ODE's hinge motor with CFM 1 / b solves force = b * (v_d - rate), within +-FMax.
    tau[i] = std::clamp(servo_damping(p) * (s.motor_rates[i] - s.body.hinge_rate(i)), -p.max_torque,
                        p.max_torque);
  }
  return tau;
}

std::uint64_t Simulation::state_hash() const {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the raw bytes of the state
  auto mix = [&h](const dReal* v, int n) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(v);
    for (size_t i = 0; i < n * sizeof(dReal); ++i) h = (h ^ bytes[i]) * 1099511628211ULL;
  };
  for (dBodyID b : impl_->body.bodies) {
    mix(dBodyGetPosition(b), 3);
    mix(dBodyGetQuaternion(b), 4);
    mix(dBodyGetLinearVel(b), 3);
    mix(dBodyGetAngularVel(b), 3);
  }
  return h;
}

}  // namespace sg
