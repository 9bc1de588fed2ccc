#include "core/experiment/graph_runs.h"

#include <chrono>
#include <cmath>

#include "core/graph/graph_recorder.h"
#include "core/experiment/servo_noise.h"
#include "core/graph/replay_trace.h"
#include "core/experiment/run_meter.h"

namespace sg {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int steps_per_sample(double sample_period, double dt) {
  const long n = std::lround(sample_period / dt);
  if (n < 1 || std::abs(n * dt - sample_period) > 1e-9)
    throw std::invalid_argument("sample period must be a whole number of simulation steps");
  return static_cast<int>(n);
}

SensoryState sense(const Simulation& sim, double motion_time) {
  return SensoryState{sim.joint_angles(), sim.fsr_forces(), motion_time};
}

}  // namespace

GraphMetadata graph_metadata_for(const RobotModel& robot, const Motion& motion,
                                 const RecordOptions& options) {
  GraphMetadata m;
  m.motion_name = motion.name;
  m.robot_name = robot.name;
  m.joint_names = robot.joint_names();
  m.fsr_names = robot.fsr_names();
  m.encoder_sigma = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(m.joint_names.size()),
                                              robot.sensors.encoder_sigma);
  m.fsr_sigma = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(m.fsr_names.size()),
                                          robot.sensors.fsr_sigma);
  m.Delta = options.Delta;
  m.period = motion.loop ? motion.period : 0.0;
  m.sample_period = options.sample_period;
  m.dwell_bin_width = options.sample_period;
  m.start_rpy = start_rpy(motion);
  return m;
}

RecordResult record_graph(const RobotModel& robot, const Motion& motion, const Condition& condition,
                          const SimConfig& config, const RecordOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  RecordResult out;
  out.graph = std::make_unique<MotionGraph>(graph_metadata_for(robot, motion, options));
  MotionGraph& graph = *out.graph;
  GraphRecorder recorder(graph, RecorderOptions{options.index, Origin::Offline});
  const int k = steps_per_sample(options.sample_period, config.dt);
  // One continuous run of many periods, or one run per execution (see graph_runs.h).
  const int runs = motion.loop ? 1 : options.executions;
  const double run_length = motion.loop ? options.executions * motion.period : motion.duration();
  const long samples = std::max(1L, std::lround(run_length / options.sample_period));
  double clock = 0;  // recorder clock: dwell times and creation times
  try {
    for (int run = 0; run < runs; ++run) {
      SimConfig c = config;
      c.seed = config.seed + static_cast<std::uint64_t>(run);
      Simulation sim(robot, condition, c, start_posture(motion), start_rpy(motion));
      sim.settle(options.settle_time);
      recorder.begin_execution(sense(sim, 0.0), clock);
      for (long s = 1; s <= samples; ++s) {
        const double t0 = static_cast<double>(s - 1) * options.sample_period;
        for (int i = 0; i < k; ++i) {
          sim.set_servo_targets(motion.sample(t0 + i * config.dt));
          sim.step();
        }
        const double t = static_cast<double>(s) * options.sample_period;
        clock += options.sample_period;
        // A new period of a periodic motion counts as a new execution (interpretation (8)).
        if (motion.loop && s < samples &&
            std::floor(t / motion.period) > std::floor(t0 / motion.period))
          graph.count_execution();
        recorder.observe(sense(sim, t), clock);
        out.simulated_s += options.sample_period;
        if (options.on_sample && !options.on_sample(graph, sim)) {
          out.stopped = true;
          break;
        }
        if (options.progress && s % 500 == 0)
          options.progress((run + static_cast<double>(s) / samples) / runs);
      }
      if (out.stopped) break;
    }
  } catch (const SimulationError& e) {
    out.ok = false;
    out.error = e.what();
  }
  out.wall_time_s = seconds_since(wall_start);
  return out;
}

ReplayResult replay_graph(const RobotModel& robot, const MotionGraph& graph,
                          const Condition& condition, const SimConfig& config,
                          const RunOptions& run_options, const ReplayOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  ReplayResult out;
  RunResult& result = out.run;
  result.mode = condition.servo_noise ? "graph + noise" : "graph";
  result.motion = graph.metadata().motion_name;
  result.condition = condition.to_string();
  result.seed = config.seed;
  if (graph.node_count() == 0) throw std::invalid_argument("cannot replay an empty graph");
  const double sample_period = graph.metadata().sample_period;
  const int k = steps_per_sample(sample_period, config.dt);
  const int metric_every =
      std::max(1, static_cast<int>(std::lround(run_options.metric_period / config.dt)));
  RunMeter meter(metric_every * config.dt, result, run_options.keep_trajectory,
                 run_options.keep_velocity_series);

  PlayerParams params;
  params.index = options.index;
  params.record_trace = options.keep_trace;
  params.sample_period = sample_period;
  GraphPlayer player(graph, params);
  GaussianNoise noise(options.noise_seed);
  if (condition.servo_noise) {
    // Sec. III-C: before each motor command, v is evaluated and the targets perturbed by
    // N(0, eta(v)^2). No noise before v(t) exists (t < 2T).
    player.set_target_hook([&](Eigen::VectorXd& q) {
      const double v = meter.velocity_cm_s();
      if (!std::isnan(v)) noise.perturb(q, eta(v));
    });
  }
  try {
    Simulation sim(robot, condition, config, graph.node(0).angles, graph.metadata().start_rpy);
    sim.settle(run_options.settle_time);
    meter.start(sim);
    double clock = 0;
    player.begin(sim.joint_angles(), sim.fsr_forces(), clock);
    const long steps = std::lround(run_options.duration / config.dt);
    const long progress_every = std::max(1L, steps / 200);
    for (long i = 0; i < steps; ++i) {
      if (i % k == 0) {
        sim.set_servo_targets(player.step(sim.joint_angles(), sim.fsr_forces(), clock));
        clock += sample_period;
        if (options.on_sample && !options.on_sample(sim, player)) break;
      }
      sim.step();
      result.duration_s = static_cast<double>(i + 1) * config.dt;
      if ((i + 1) % metric_every == 0) meter.sample(sim, result.duration_s);
      if (run_options.progress && (i + 1) % progress_every == 0)
        run_options.progress(static_cast<double>(i + 1) / steps);
    }
    meter.finish(sim);
  } catch (const SimulationError& e) {
    result.ok = false;
    result.error = e.what();
  }
  GraphReplayStats& g = result.graph;
  g.present = true;
  g.offline_nodes = static_cast<long>(graph.node_count());
  g.edge_commands = player.stats().edge_commands;
  g.reach_commands = player.stats().reach_commands;
  g.hold_commands = player.stats().hold_commands;
  g.stalled_edges = player.stats().stalled_edges;
  g.mean_transition_time_s = player.stats().mean_transition_time();
  if (const ReplayTrace* trace = player.trace()) {
    g.visited_offline_nodes = static_cast<long>(trace->visited_offline_nodes().size());
    g.new_states = static_cast<long>(trace->online_nodes().size());
    out.trace = std::make_unique<MotionGraph>(trace->graph());
  }
  result.wall_time_s = seconds_since(wall_start);
  return out;
}

}  // namespace sg
