#include "core/experiment/open_loop_run.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "core/experiment/disturbance_observer.h"
#include "core/experiment/keyframe_source.h"
#include "core/experiment/noisy_transition_source.h"
#include "core/experiment/run_meter.h"

namespace sg {

Eigen::VectorXd start_posture(const Motion& motion) {
  return motion.sample(0.0);
}

Eigen::Vector3d start_rpy(const Motion& motion) {
  return Eigen::Vector3d(motion.start.roll, motion.start.pitch, motion.start.yaw);
}

int metric_sample_every(const RunOptions& options, const SimConfig& config) {
  return std::max(1, static_cast<int>(std::lround(options.metric_period / config.dt)));
}

RunResult run_open_loop(const RobotModel& robot, const Motion& motion, const Condition& condition,
                        const SimConfig& config, const RunOptions& options) {
  if (options.reflex && condition.servo_noise)
    throw std::invalid_argument("the reflex baseline has no servo-noise version (condition " +
                                condition.to_string() + ")");
  RunResult result;
  result.mode = options.reflex          ? "reflex"
                : condition.servo_noise ? "open-loop (linear transitions + noise)"
                                        : "open-loop";
  result.motion = motion.name;
  result.condition = condition.to_string();
  result.seed = config.seed;
  result.tempo = options.tempo;
  RunMeter meter(metric_sample_every(options, config), config.dt, result, options.keep_trajectory,
                 options.keep_velocity_series);
  std::unique_ptr<TargetSource> source;
  if (options.reflex)
    source = std::make_unique<TorsoReflexSource>(motion, robot, config.dt, *options.reflex,
                                                 options.tempo);
  else if (condition.servo_noise)
    source = std::make_unique<NoisyTransitionSource>(motion, config.dt, options.transition_time,
                                                     options.noise_seed, meter, options.tempo,
                                                     options.eta);
  else
    source = std::make_unique<KeyFrameSource>(motion, config.dt, options.tempo);
  std::vector<RunObserver*> observers{&meter};
  std::optional<RecoveryRuler> ruler;
  std::optional<DisturbanceObserver> disturbance;
  if (has_disturbance(condition)) {
    if (options.recovery_ruler)
      ruler.emplace(*options.recovery_ruler, options.recovery_all_nodes
                                                 ? RecoveryRuler::Nodes::AllOffline
                                                 : RecoveryRuler::Nodes::MainCycle);
    disturbance.emplace(condition, ruler ? &*ruler : nullptr, metric_sample_every(options, config),
                        result.disturbance);
    observers.push_back(&*disturbance);
  }
  observers.insert(observers.end(), options.observers.begin(), options.observers.end());
  const RunSetup setup{robot,
                       condition,
                       config,
                       start_posture(motion),
                       start_rpy(motion),
                       options.settle_time,
                       steps_in(options.duration, config),
                       options.progress};
  const RunOutcome outcome = run_simulation(setup, *source, observers);
  result.ok = outcome.ok;
  result.error = outcome.error;
  result.duration_s = static_cast<double>(outcome.steps) * config.dt;
  result.wall_time_s = outcome.wall_time_s;
  return result;
}

}  // namespace sg
