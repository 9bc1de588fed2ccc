// One open-loop run: the robot is placed in the motion's first posture, held there while it
// settles, then the key-frame motion q(t) is fed to the servos at every step (feed-forward,
// no sensory feedback) for the given duration, while the run's metrics are measured.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/experiment/run_loop.h"
#include "core/experiment/run_result.h"
#include "core/experiment/servo_noise.h"
#include "core/experiment/torso_reflex_source.h"
#include "core/robot/robot_model.h"
#include "core/sim/condition.h"
#include "core/sim/simulation.h"
#include "keyframes/motion.h"

namespace sg {

class MotionGraph;

struct RunOptions {
  double duration = 240;             // s of motion after settling (the paper measures 4 minutes)
  double settle_time = kSettleTime;  // s holding q(0) before the motion's clock starts
  double metric_period = 0.01;       // s between COM/roll samples for the metrics
  bool keep_trajectory = false;      // store the COM trajectory in the result
  // Store v(t) per metric sample in the result (the plots). Off for hours-long runs that
  // need only the metrics: then a run's memory does not grow with its duration.
  bool keep_velocity_series = true;
  // With servo noise (condition `noise`, Sec. III-C) the open-loop baseline is played as the
  // paper did: linear transitions over transition_time between nominal postures, each
  // target perturbed by Gaussian noise of standard deviation eta(v).
  double transition_time = 0.045;  // s, t_T (the paper measured 45 ms in graph replay)
  // Open-loop: plays q(tempo * t) (KeyFrameSource; under noise, the nominal postures of the
  // transitions). 1 is the motion as authored.
  double tempo = 1.0;
  std::uint64_t noise_seed = 0;
  // The sensory-feedback baseline (torso_reflex_source.h): the key-frames plus torso attitude
  // reflexes with these gains instead of plain open-loop; mode "reflex". It has no servo-noise
  // version: with condition `noise` the run throws std::invalid_argument.
  std::optional<ReflexGains> reflex;
  // eta(v) of the servo noise, open-loop and graph replay alike (Sec. III-C; tune-noise
  // searches it).
  EtaParams eta = EtaParams::paper();
  // Called now and then with the fraction done (0..1); may be empty.
  std::function<void(double)> progress;
  // More observers of the run, called after the run's own (its meter) at every step; one
  // returning false ends the run there (the app's stop button). They run on the simulating
  // thread: the app copies what it draws there, under its own lock.
  std::vector<RunObserver*> observers;
  // Under a disturbance (condition push=F@T or obstacle=H@X) the run's result gets
  // RunResult::disturbance (DisturbanceObserver); recovery is measured against this graph's
  // main cycle. Open-loop: not measured when null; graph replay: the replayed graph when null.
  const MotionGraph* recovery_ruler = nullptr;
  // Which of its nodes are known states (RecoveryRuler::Nodes): every offline node (true,
  // chosen on training seeds: docs/interpretation.md "Recovery time") or the main cycle.
  bool recovery_all_nodes = true;
};

// Never throws for a run that blows up: the result then has ok = false and the error.
// Before v(t) is defined (the first 2T = 8 s) eta has no velocity to read and no noise is
// added (interpretation: noise before 2T).
RunResult run_open_loop(const RobotModel& robot, const Motion& motion, const Condition& condition,
                        const SimConfig& config, const RunOptions& options);

// The steps between two metric samples (options.metric_period, at least one step).
int metric_sample_every(const RunOptions& options, const SimConfig& config);

// The start posture and orientation of a motion, as the Simulation constructor takes them.
Eigen::VectorXd start_posture(const Motion& motion);
Eigen::Vector3d start_rpy(const Motion& motion);

}  // namespace sg
