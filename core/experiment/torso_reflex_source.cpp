#include "core/experiment/torso_reflex_source.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sg {

namespace {

// The indices of the joints of these names that the robot has.
std::vector<int> joints_named(const RobotModel& robot, std::initializer_list<const char*> names) {
  std::vector<int> out;
  for (const char* n : names)
    if (const int i = robot.joint_index(n); i >= 0) out.push_back(i);
  return out;
}

}  // namespace

ReflexGains chosen_reflex_gains() {
  // tune_reflex.py's coordinate search on training seeds 1-5, every condition on each, 60 s runs
  // (docs/future_work.md, section 5): roll over -2, -0.5, 0, 0.5, 2 (-0.5 best, 5.96 cm/s: with
  // none, 3 of 5 slope runs tip over before 60 s), then pitch over -2, -0.5, 0.5, 1, 2 (1 best,
  // 6.22), then roll and pitch damping 0.05, 0.2 (each lost).
  ReflexGains g;
  g.roll_kp = -0.5;
  g.pitch_kp = 1.0;
  return g;
}

TorsoReflexSource::TorsoReflexSource(const Motion& motion, const RobotModel& robot, double dt,
                                     ReflexGains gains, double tempo)
    : keyframes_(motion, dt, tempo), gains_(gains), dt_(dt) {
  for (const double g : {gains.roll_kp, gains.roll_kd, gains.pitch_kp, gains.pitch_kd})
    if (!std::isfinite(g)) throw std::invalid_argument("the reflex gains must be finite");
  if (!(gains.pitch_time_constant > 0) || !std::isfinite(gains.pitch_time_constant))
    throw std::invalid_argument("the reflex's pitch time constant must be finite and > 0");
  roll_joints_ =
      joints_named(robot, {"l_hip_roll", "r_hip_roll", "l_shoulder_roll", "r_shoulder_roll"});
  pitch_joints_ =
      joints_named(robot, {"l_hip_pitch", "r_hip_pitch", "l_shoulder_pitch", "r_shoulder_pitch"});
  knee_joints_ = joints_named(robot, {"l_knee_pitch", "r_knee_pitch"});
}

void TorsoReflexSource::reset(double roll, double elevation) {
  prev_roll_ = roll;
  prev_elevation_ = elevation;
  mean_elevation_ = elevation;
  u_roll_ = u_pitch_ = 0;
}

void TorsoReflexSource::begin(const Simulation& sim) {
  reset(sim.torso_roll(), sim.torso_elevation());
}

TorsoReflexSource::Commands TorsoReflexSource::commands(double roll, double elevation) {
  const double roll_rate = (roll - prev_roll_) / dt_;
  const double pitch_rate = (elevation - prev_elevation_) / dt_;
  const double pitch_error = elevation - mean_elevation_;
  Commands c;
  c.roll = -(gains_.roll_kp * roll + gains_.roll_kd * roll_rate);
  c.pitch = -(gains_.pitch_kp * pitch_error + gains_.pitch_kd * pitch_rate);
  // A first-order low-pass, stable for any time constant (backward Euler).
  mean_elevation_ += (elevation - mean_elevation_) * dt_ / (gains_.pitch_time_constant + dt_);
  prev_roll_ = roll;
  prev_elevation_ = elevation;
  u_roll_ = c.roll;
  u_pitch_ = c.pitch;
  return c;
}

const Eigen::VectorXd& TorsoReflexSource::targets(const Simulation& sim, long step) {
  q_ = keyframes_.targets(sim, step);
  // Zero gains leave the key-frames' targets untouched, not + 0.0 (which turns -0.0 into +0.0):
  // the baseline is then open-loop to the bit.
  if (gains_.zero()) return q_;
  const Commands c = commands(sim.torso_roll(), sim.torso_elevation());
  for (const int j : roll_joints_) q_[j] += c.roll;
  for (const int j : pitch_joints_) q_[j] += c.pitch;
  for (const int j : knee_joints_) q_[j] -= c.pitch;
  return q_;
}

}  // namespace sg
