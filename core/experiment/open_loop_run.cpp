#include "core/experiment/open_loop_run.h"

#include <chrono>
#include <cmath>

#include "core/experiment/servo_noise.h"
#include "core/experiment/run_meter.h"

namespace sg {

Eigen::VectorXd start_posture(const Motion& motion) {
  return motion.sample(0.0);
}

Eigen::Vector3d start_rpy(const Motion& motion) {
  return Eigen::Vector3d(motion.start.roll, motion.start.pitch, motion.start.yaw);
}

namespace {

// The open-loop baseline of the noise experiment: every transition_time a new target, the
// nominal posture at the end of the transition plus noise eta(v); in between, targets move
// linearly from the previous (noisy) target.
class NoisyTransitions {
 public:
  NoisyTransitions(const Motion& motion, double transition_time, std::uint64_t seed)
      : motion_(motion), t_T_(transition_time), noise_(seed) {
    from_ = to_ = motion.sample(0.0);
  }

  Eigen::VectorXd targets(double t, double v_cm_s) {
    while (t >= next_start_) {
      from_ = to_;
      start_ = next_start_;
      next_start_ += t_T_;
      to_ = motion_.sample(next_start_);
      if (!std::isnan(v_cm_s)) noise_.perturb(to_, eta(v_cm_s));
    }
    const double a = (t - start_) / t_T_;
    return from_ + a * (to_ - from_);
  }

 private:
  const Motion& motion_;
  double t_T_;
  GaussianNoise noise_;
  Eigen::VectorXd from_, to_;
  double start_ = 0, next_start_ = 0;
};

}  // namespace

RunResult run_open_loop(const RobotModel& robot, const Motion& motion, const Condition& condition,
                        const SimConfig& config, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;
  result.mode = condition.servo_noise ? "open-loop (linear transitions + noise)" : "open-loop";
  result.motion = motion.name;
  result.condition = condition.to_string();
  result.seed = config.seed;
  if (condition.servo_noise && !(options.transition_time > 0))
    throw std::invalid_argument("open-loop noise baseline needs a positive transition time");
  const int metric_every =
      std::max(1, static_cast<int>(std::lround(options.metric_period / config.dt)));
  RunMeter meter(metric_every * config.dt, result, options.keep_trajectory,
                 options.keep_velocity_series);
  NoisyTransitions noisy(motion, options.transition_time, options.noise_seed);
  try {
    Simulation sim(robot, condition, config, start_posture(motion), start_rpy(motion));
    sim.settle(options.settle_time);
    meter.start(sim);
    const long steps = std::lround(options.duration / config.dt);
    const long progress_every = std::max(1L, steps / 200);
    for (long i = 0; i < steps; ++i) {
      const double t = static_cast<double>(i) * config.dt;  // motion time of this step
      sim.set_servo_targets(condition.servo_noise ? noisy.targets(t, meter.velocity_cm_s())
                                                  : motion.sample(t));
      sim.step();
      result.duration_s = static_cast<double>(i + 1) * config.dt;
      if ((i + 1) % metric_every == 0) meter.sample(sim, result.duration_s);
      if (options.progress && (i + 1) % progress_every == 0)
        options.progress(static_cast<double>(i + 1) / steps);
      if (options.on_step && !options.on_step(sim, result.duration_s)) break;
    }
    meter.finish(sim);
  } catch (const SimulationError& e) {
    result.ok = false;
    result.error = e.what();
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace sg
