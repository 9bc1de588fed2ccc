// What the whole control loop costs over bare ODE stepping of the same robot (issue target:
// at most 10 %), and the real-time factor. Both benchmarks crawl the built-in motion on flat
// ground so the contact load is the real one. "Bare" is the servo torques (the robot would
// collapse onto another contact load without them), collision and dWorldQuickStep; the whole
// loop adds sampling q(t), the encoders and FSRs (contact feedback), the blow-up checks and
// the metrics. Run in one process and compare the ratio (machines are shared and noisy).
#include <benchmark/benchmark.h>

#include "core/experiment/keyframe_source.h"
#include "core/experiment/open_loop_run.h"
#include "core/experiment/run_loop.h"
#include "core/experiment/run_meter.h"
#include "core/robot/robot_loader.h"
#include "core/sim/simulation.h"
#include "keyframes/motion_file.h"

namespace {

struct Scene {
  sg::RobotModel robot =
      sg::load_robot(std::string(SG_SOURCE_DIR) + "/assets/robot/humanoid22.urdf");
  sg::Motion motion = sg::load_motion(std::string(SG_SOURCE_DIR) + "/assets/motions/crawl.json",
                                      robot.joint_limits());
};

const Scene& scene() {
  static const Scene s;
  return s;
}

// Bare ODE stepping: collision + dWorldQuickStep, nothing else.
void BM_BareOdeStep(benchmark::State& state) {
  sg::Simulation sim(scene().robot, sg::Condition{}, sg::SimConfig{},
                     sg::start_posture(scene().motion), sg::start_rpy(scene().motion));
  sim.settle(sg::kSettleTime);  // as the whole loop does
  // The crawl's targets, precomputed: sampling q(t) belongs to the whole loop's cost.
  const double dt = sim.config().dt;
  std::vector<Eigen::VectorXd> targets;
  for (int i = 0; i < 20000; ++i) targets.push_back(scene().motion.sample(i * dt));
  size_t i = 0;
  for (auto _ : state) {
    sim.set_servo_targets(targets[i++ % targets.size()]);
    sim.step_physics_only();
  }
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareOdeStep)->MinTime(2.0);

// The whole loop of an open-loop run, as run_open_loop runs it (the run loop, one step per
// iteration): q(t) from the key-frames, servos, sensors (encoders, FSRs), blow-up checks and
// the metrics sampled every 10 ms.
void BM_WholeLoopStep(benchmark::State& state) {
  const sg::SimConfig config;
  sg::Simulation sim(scene().robot, sg::Condition{}, config, sg::start_posture(scene().motion),
                     sg::start_rpy(scene().motion));
  sim.settle(sg::kSettleTime);
  sg::RunResult result;
  sg::RunMeter meter(sg::metric_sample_every(sg::RunOptions{}, config), config.dt, result, false,
                     false);
  sg::KeyFrameSource source(scene().motion, config.dt);
  sg::RunObserver* const observers[] = {&meter};
  sg::RunStepper run(sim, source, observers);
  run.begin();
  for (auto _ : state) run.step();
  benchmark::DoNotOptimize(meter.velocity_cm_s());
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * config.dt, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WholeLoopStep)->MinTime(2.0);

}  // namespace
