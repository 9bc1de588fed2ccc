// What the whole control loop costs over bare ODE stepping of the same robot (issue target:
// at most 10 %), and the real-time factor. Both benchmarks crawl the built-in motion on flat
// ground so the contact load is the real one. "Bare" is the servo torques (the robot would
// collapse onto another contact load without them), collision and dWorldQuickStep; the whole
// loop adds sampling q(t), the encoders and FSRs (contact feedback), the blow-up checks and
// the metrics. Run in one process and compare the ratio (machines are shared and noisy).
#include <benchmark/benchmark.h>

#include "core/experiment/metrics.h"
#include "core/experiment/open_loop_run.h"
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
  for (int i = 0; i < 1000; ++i) sim.step();  // settle, as the whole loop does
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

// The whole loop of an open-loop run: q(t) from the key-frames, servos, sensors (encoders,
// FSRs), blow-up checks and the metrics sampled every 10 ms.
void BM_WholeLoopStep(benchmark::State& state) {
  const sg::SimConfig config;
  sg::Simulation sim(scene().robot, sg::Condition{}, config, sg::start_posture(scene().motion),
                     sg::start_rpy(scene().motion));
  for (int i = 0; i < 1000; ++i) sim.step();
  sg::VelocityMeter velocity(0.01);
  sg::RunningVariance roll;
  long i = 0;
  for (auto _ : state) {
    sim.set_servo_targets(scene().motion.sample(static_cast<double>(i % 20000) * config.dt));
    sim.step();
    if (++i % 10 == 0) {
      velocity.add(sim.center_of_mass());
      roll.add(sim.torso_roll());
    }
  }
  benchmark::DoNotOptimize(velocity.current());
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * config.dt, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WholeLoopStep)->MinTime(2.0);

}  // namespace
