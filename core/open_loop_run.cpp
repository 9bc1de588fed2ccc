#include "core/open_loop_run.h"

#include <chrono>
#include <cmath>

#include "core/metrics.h"

namespace sg {

Eigen::VectorXd start_posture(const Motion& motion) { return motion.sample(0.0); }

Eigen::Vector3d start_rpy(const Motion& motion) {
  return Eigen::Vector3d(motion.start.roll, motion.start.pitch, motion.start.yaw);
}

namespace {

// Accumulates the metrics of a run from periodic samples of the simulation.
struct RunMeter {
  VelocityMeter velocity;
  RunningVariance roll;
  RunningVariance elevation;
  RunningVariance height;
  RunResult& result;
  bool keep_trajectory;

  RunMeter(double period, RunResult& r, bool keep) : velocity(period), result(r), keep_trajectory(keep) {}

  void sample(const Simulation& sim, double t) {
    const Eigen::Vector3d com = sim.center_of_mass();
    velocity.add(com);
    const double r = sim.torso_roll();
    roll.add(r);
    elevation.add(sim.torso_elevation());
    height.add(com.z());
    if (result.fall_time_s < 0 && std::abs(r) > 60.0 * M_PI / 180.0) result.fall_time_s = t;
    if (keep_trajectory) result.com_trajectory.push_back(com);
  }

  void finish(const Simulation& sim) {
    result.com_end = sim.center_of_mass();
    result.forward_progress_m = result.com_end.x() - result.com_start.x();
    const double v = velocity.mean();
    result.mean_velocity_cm_s = std::isnan(v) ? 0.0 : 100.0 * v;
    result.roll_variance_rad2 = roll.count() ? roll.variance() : 0.0;
    result.roll_mean_rad = roll.mean();
    result.mean_torso_elevation_rad = elevation.mean();
    result.mean_com_height_m = height.mean();
    result.velocity_cm_s.clear();
    for (double x : velocity.history()) result.velocity_cm_s.push_back(100.0 * x);
    result.sample_period_s = velocity.sample_period();
  }
};

}  // namespace

RunResult run_open_loop(const RobotModel& robot, const Motion& motion, const Condition& condition,
                        const SimConfig& config, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;
  result.mode = "open-loop";
  result.motion = motion.name;
  result.condition = condition.to_string();
  result.seed = config.seed;
  const int metric_every = std::max(1, static_cast<int>(std::lround(options.metric_period / config.dt)));
  RunMeter meter(metric_every * config.dt, result, options.keep_trajectory);
  try {
    Simulation sim(robot, condition, config, start_posture(motion), start_rpy(motion));
    const long settle_steps = std::lround(options.settle_time / config.dt);
    for (long i = 0; i < settle_steps; ++i) sim.step();
    result.com_start = sim.center_of_mass();
    const long steps = std::lround(options.duration / config.dt);
    const long progress_every = std::max(1L, steps / 200);
    for (long i = 0; i < steps; ++i) {
      const double t = static_cast<double>(i) * config.dt;  // motion time of this step
      sim.set_servo_targets(motion.sample(t));
      sim.step();
      result.duration_s = static_cast<double>(i + 1) * config.dt;
      if ((i + 1) % metric_every == 0) meter.sample(sim, result.duration_s);
      if (options.progress && (i + 1) % progress_every == 0) options.progress(static_cast<double>(i + 1) / steps);
    }
    meter.finish(sim);
  } catch (const SimulationError& e) {
    result.ok = false;
    result.error = e.what();
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace sg
