// The cost of one simulated step, three ways side by side, on flat ground and on the paper's
// rough terrain (Arg 0: flat, 1: rough), all through the crawl so the contact load is the real
// one (issue 12; DESIGN.md "Performance"):
//   BM_BareOdeStep      servo torques, collision and dWorldQuickStep only (the robot would
//                       collapse onto another contact load without the servos);
//   BM_OpenLoopStep     the run loop of an open-loop run: q(t), sensors (encoders, FSRs),
//                       blow-up checks and the metrics, as run_open_loop runs it;
//   BM_ReplayStep       the run loop of a graph replay: the GraphPlayer deciding at every
//                       sensor sample (nearest node, the virtual-time rule, its trace), as
//                       replay_graph runs it.
// real_time_factor is simulated seconds per CPU second of this thread (one core). Run them in
// one process and compare ratios: machines are shared and noisy.
#include <benchmark/benchmark.h>

#include <ctime>
#include <memory>

#include "core/experiment/graph_player_source.h"
#include "core/experiment/graph_runs.h"
#include "core/experiment/keyframe_source.h"
#include "core/experiment/open_loop_run.h"
#include "core/experiment/run_loop.h"
#include "core/experiment/run_meter.h"
#include "core/graph/graph_pruning.h"
#include "core/robot/robot_loader.h"
#include "core/sim/simulation.h"
#include "keyframes/motion_file.h"

namespace {

struct Scene {
  sg::RobotModel robot =
      sg::load_robot(std::string(SG_SOURCE_DIR) + "/assets/robot/humanoid22.urdf");
  sg::Motion motion = sg::load_motion(std::string(SG_SOURCE_DIR) + "/assets/motions/crawl.json",
                                      robot.joint_limits());
  // A graph recorded as the protocol's --quick records it (20 periods on flat ground).
  sg::MotionGraph graph = [this] {
    sg::RecordOptions o;
    o.executions = 20;
    return sg::prune(*sg::record_graph(robot, motion, sg::Condition{}, sg::SimConfig{}, o).graph);
  }();
};

const Scene& scene() {
  static const Scene s;
  return s;
}

sg::Condition condition_of(const benchmark::State& state) {
  return sg::Condition::parse(state.range(0) ? "rough" : "flat");
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Steps the loop (or the bare physics) once per iteration and reports the real-time factor per
// core from the thread's CPU time.
template <typename StepFn>
void measure(benchmark::State& state, double dt, StepFn&& step_once) {
  const double cpu0 = thread_cpu_seconds();
  for (auto _ : state) step_once();
  const double cpu = thread_cpu_seconds() - cpu0;
  const double steps = static_cast<double>(state.iterations());
  state.counters["us_per_step"] = 1e6 * cpu / steps;
  state.counters["real_time_factor"] = steps * dt / cpu;
  state.SetLabel(state.range(0) ? "rough" : "flat");
}

void BM_BareOdeStep(benchmark::State& state) {
  sg::Simulation sim(scene().robot, condition_of(state), sg::SimConfig{},
                     sg::start_posture(scene().motion), sg::start_rpy(scene().motion));
  sim.settle(sg::kSettleTime);  // as the whole loop does
  // The crawl's targets, precomputed: sampling q(t) belongs to the whole loop's cost.
  const double dt = sim.config().dt;
  std::vector<Eigen::VectorXd> targets;
  for (int i = 0; i < 20000; ++i) targets.push_back(scene().motion.sample(i * dt));
  size_t i = 0;
  measure(state, dt, [&] {
    sim.set_servo_targets(targets[i++ % targets.size()]);
    sim.step_physics_only();
  });
}
BENCHMARK(BM_BareOdeStep)->Arg(0)->Arg(1)->MinTime(2.0);

void BM_OpenLoopStep(benchmark::State& state) {
  const sg::SimConfig config;
  sg::Simulation sim(scene().robot, condition_of(state), config, sg::start_posture(scene().motion),
                     sg::start_rpy(scene().motion));
  sim.settle(sg::kSettleTime);
  sg::RunResult result;
  sg::RunMeter meter(sg::metric_sample_every(sg::RunOptions{}, config), config.dt, result, false,
                     false);
  sg::KeyFrameSource source(scene().motion, config.dt);
  sg::RunObserver* const observers[] = {&meter};
  sg::RunStepper run(sim, source, observers);
  run.begin();
  measure(state, config.dt, [&] { run.step(); });
  benchmark::DoNotOptimize(meter.velocity_cm_s());
}
BENCHMARK(BM_OpenLoopStep)->Arg(0)->Arg(1)->MinTime(2.0);

void BM_ReplayStep(benchmark::State& state) {
  const sg::SimConfig config;
  const sg::MotionGraph& graph = scene().graph;
  sg::Simulation sim(scene().robot, condition_of(state), config, graph.node(0).angles,
                     graph.metadata().start_rpy);
  sim.settle(sg::kSettleTime);
  sg::RunResult result;
  sg::RunMeter meter(sg::metric_sample_every(sg::RunOptions{}, config), config.dt, result, false,
                     false);
  sg::PlayerParams params;
  params.sample_period = graph.metadata().sample_period;
  sg::GraphPlayerSource source(graph, params,
                               sg::steps_per_sample(params.sample_period, config.dt));
  sg::RunObserver* const observers[] = {&meter};
  sg::RunStepper run(sim, source, observers);
  run.begin();
  measure(state, config.dt, [&] { run.step(); });
  benchmark::DoNotOptimize(meter.velocity_cm_s());
}
BENCHMARK(BM_ReplayStep)->Arg(0)->Arg(1)->MinTime(2.0);

}  // namespace
