#include "core/experiment/run_meter.h"

#include <cmath>

namespace sg {

namespace {
constexpr double kRolledOver = 60.0 * M_PI / 180.0;  // torso roll beyond this: tipped over
}

RunMeter::RunMeter(int sample_every, double dt, RunResult& result, bool keep_trajectory,
                   bool keep_velocity_series)
    : sample_every_(sample_every),
      dt_(dt),
      velocity_(sample_every * dt, kVelocityWindow, keep_velocity_series),
      result_(result),
      keep_trajectory_(keep_trajectory) {}

void RunMeter::begin(const Simulation& sim) {
  result_.com_start = sim.center_of_mass();
}

bool RunMeter::after_step(const Simulation& sim, long steps_done) {
  if (steps_done % sample_every_ == 0) sample(sim, static_cast<double>(steps_done) * dt_);
  return true;
}

void RunMeter::sample(const Simulation& sim, double t) {
  const Eigen::Vector3d com = sim.center_of_mass();
  velocity_.add(com);
  const double r = sim.torso_roll();
  roll_.add(r);
  elevation_.add(sim.torso_elevation());
  height_.add(com.z());
  if (result_.fall_time_s < 0 && std::abs(r) > kRolledOver) result_.fall_time_s = t;
  // Unwrap: samples are 10 ms apart, far less than half a turn.
  const double h = sim.torso_heading();
  heading_turned_ += std::remainder(h - last_heading_, 2 * M_PI);
  last_heading_ = h;
  if (keep_trajectory_) {
    result_.com_trajectory.push_back(com);
    result_.torso_roll_rad.push_back(r);
    result_.torso_heading_rad.push_back(heading_turned_);
  }
}

double RunMeter::velocity_cm_s() const {
  return 100.0 * velocity_.current();
}

void RunMeter::finish(const Simulation& sim) {
  result_.com_end = sim.center_of_mass();
  result_.forward_progress_m = result_.com_end.x() - result_.com_start.x();
  result_.heading_change_rad = heading_turned_;
  result_.final_posture = sim.true_joint_angles();
  result_.final_torso_elevation_rad = sim.torso_elevation();
  result_.final_torso_front_z = sim.torso_front_z();
  const double v = velocity_.mean();
  result_.velocity_measured = !std::isnan(v);
  result_.mean_velocity_cm_s = result_.velocity_measured ? 100.0 * v : 0.0;
  result_.roll_variance_rad2 = roll_.count() ? roll_.variance() : 0.0;
  result_.roll_mean_rad = roll_.mean();
  result_.mean_torso_elevation_rad = elevation_.mean();
  result_.mean_com_height_m = height_.mean();
  result_.velocity_cm_s.clear();
  for (double x : velocity_.history()) result_.velocity_cm_s.push_back(100.0 * x);
  result_.sample_period_s = velocity_.sample_period();
}

}  // namespace sg
