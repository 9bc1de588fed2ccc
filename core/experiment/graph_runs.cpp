#include "core/experiment/graph_runs.h"

#include <cmath>

#include "core/experiment/graph_recorder_observer.h"
#include "core/experiment/keyframe_source.h"
#include "core/graph/graph_recorder.h"
#include "core/graph/replay_trace.h"

namespace sg {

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
                                          robot.sensors.fsr_sigma * options.fsr_sigma_scale);
  m.Delta = options.Delta;
  m.time_scale = options.time_scale;
  m.period = motion.loop ? motion.period : 0.0;
  m.sample_period = options.sample_period;
  m.dwell_bin_width = options.sample_period;
  m.start_rpy = start_rpy(motion);
  return m;
}

GraphRecording::GraphRecording(const RobotModel& robot, const Motion& motion,
                               const Condition& condition, const SimConfig& config,
                               const RecordOptions& options)
    : robot_(robot),
      motion_(motion),
      condition_(condition),
      config_(config),
      options_(options),
      graph_(std::make_unique<MotionGraph>(graph_metadata_for(robot, motion, options))) {}

RecordResult GraphRecording::run() {
  RecordResult out;
  GraphRecorder recorder(*graph_, RecorderOptions{options_.index, Origin::Offline});
  const int k = steps_per_sample(options_.sample_period, config_.dt);
  // One continuous run of many periods, or one run per execution (see graph_runs.h).
  const bool continuous = motion_.loop && options_.continuous_periodic;
  const int runs = continuous ? 1 : options_.executions;
  const double run_length = continuous     ? options_.executions * motion_.period
                            : motion_.loop ? motion_.period
                                           : motion_.duration();
  const int warmup = continuous ? std::max(0, options_.warmup_periods) : 0;
  // The recording begins at the first sample at or after the warm-up's last period boundary
  // (the boundary itself is then no second execution).
  const long warmup_samples =
      static_cast<long>(std::ceil(warmup * motion_.period / options_.sample_period - 1e-9));
  // The run ends where the last recorded period does (counted from the start, so that its
  // end is a period boundary however the period divides into samples).
  const long samples =
      std::max(warmup_samples + 1,
               std::lround((run_length + warmup * motion_.period) / options_.sample_period));
  GraphRecorderObserver observer(recorder, *graph_, motion_, k, options_.sample_period, samples,
                                 warmup_samples);
  std::vector<RunObserver*> observers{&observer};
  observers.insert(observers.end(), options_.observers.begin(), options_.observers.end());
  for (int run = 0; run < runs; ++run) {
    SimConfig c = config_;
    c.seed = config_.seed + static_cast<std::uint64_t>(run);
    KeyFrameSource source(motion_, c.dt);
    RunSetup setup{robot_,
                   condition_,
                   c,
                   start_posture(motion_),
                   start_rpy(motion_),
                   options_.settle_time,
                   samples * k,
                   {}};
    if (options_.progress)
      setup.progress = [&, run](double f) { options_.progress((run + f) / runs); };
    const RunOutcome outcome = run_simulation(setup, source, observers);
    out.wall_time_s += outcome.wall_time_s;
    if (!outcome.ok) {
      out.ok = false;
      out.error = outcome.error;
      break;
    }
    if (outcome.stopped) {
      out.stopped = true;
      break;
    }
  }
  out.simulated_s = observer.simulated_s();
  out.graph = std::move(graph_);
  return out;
}

RecordResult record_graph(const RobotModel& robot, const Motion& motion, const Condition& condition,
                          const SimConfig& config, const RecordOptions& options) {
  return GraphRecording(robot, motion, condition, config, options).run();
}

namespace {
PlayerParams player_params(const MotionGraph& graph, const ReplayOptions& options) {
  if (graph.node_count() == 0) throw std::invalid_argument("cannot replay an empty graph");
  PlayerParams params = options.player;
  params.index = options.index;
  params.record_trace = options.keep_trace;
  params.record_decisions = options.record_decisions;
  params.sample_period = graph.metadata().sample_period;
  return params;
}
}  // namespace

GraphReplay::GraphReplay(const RobotModel& robot, const MotionGraph& graph,
                         const Condition& condition, const SimConfig& config,
                         const RunOptions& run_options, const ReplayOptions& options)
    : robot_(robot),
      graph_(graph),
      condition_(condition),
      config_(config),
      run_options_(run_options),
      noise_(options.noise_seed) {
  const PlayerParams params = player_params(graph, options);
  RunResult& result = out_.run;
  result.mode = condition.servo_noise ? "graph + noise" : "graph";
  result.motion = graph.metadata().motion_name;
  result.condition = condition.to_string();
  result.seed = config.seed;
  meter_ =
      std::make_unique<RunMeter>(metric_sample_every(run_options, config), config.dt, result,
                                 run_options.keep_trajectory, run_options.keep_velocity_series);
  source_ = std::make_unique<GraphPlayerSource>(graph, params,
                                                steps_per_sample(params.sample_period, config.dt));
  if (condition.servo_noise) {
    // Sec. III-C: before each motor command, v is evaluated and the targets perturbed by
    // N(0, eta(v)^2). No noise before v(t) exists (t < 2T).
    source_->player().set_target_hook([this](Eigen::VectorXd& q) {
      const double v = meter_->velocity_cm_s();
      if (!std::isnan(v)) noise_.perturb(q, eta(v, run_options_.eta));
    });
  }
}

ReplayResult GraphReplay::run() {
  std::vector<RunObserver*> observers{meter_.get()};
  if (has_disturbance(condition_)) {
    ruler_ = std::make_unique<RecoveryRuler>(
        run_options_.recovery_ruler ? *run_options_.recovery_ruler : graph_,
        run_options_.recovery_all_nodes ? RecoveryRuler::Nodes::AllOffline
                                        : RecoveryRuler::Nodes::MainCycle);
    disturbance_ = std::make_unique<DisturbanceObserver>(
        condition_, ruler_.get(), metric_sample_every(run_options_, config_), out_.run.disturbance);
    observers.push_back(disturbance_.get());
  }
  observers.insert(observers.end(), run_options_.observers.begin(), run_options_.observers.end());
  const RunSetup setup{robot_,
                       condition_,
                       config_,
                       graph_.node(0).angles,
                       graph_.metadata().start_rpy,
                       run_options_.settle_time,
                       steps_in(run_options_.duration, config_),
                       run_options_.progress};
  const RunOutcome outcome = run_simulation(setup, *source_, observers);
  RunResult& result = out_.run;
  result.ok = outcome.ok;
  result.error = outcome.error;
  result.duration_s = static_cast<double>(outcome.steps) * config_.dt;
  const GraphPlayer& player = source_->player();
  GraphReplayStats& g = result.graph;
  g.present = true;
  g.offline_nodes = static_cast<long>(graph_.node_count());
  g.edge_commands = player.stats().edge_commands;
  g.reach_commands = player.stats().reach_commands;
  g.hold_commands = player.stats().hold_commands;
  g.stalled_edges = player.stats().stalled_edges;
  g.mean_transition_time_s = player.stats().mean_transition_time();
  result.tempo = player.stats().tempo();
  g.set_decisions(player.stats().decisions, graph_.metadata());
  out_.decisions = player.decisions();
  if (const ReplayTrace* trace = player.trace()) {
    g.visited_offline_nodes = static_cast<long>(trace->visited_offline_nodes().size());
    g.new_states = static_cast<long>(trace->online_nodes().size());
    out_.trace = std::make_unique<MotionGraph>(trace->graph());
    out_.trace_transitions = trace->transitions();
  }
  result.wall_time_s = outcome.wall_time_s;
  return std::move(out_);
}

ReplayResult replay_graph(const RobotModel& robot, const MotionGraph& graph,
                          const Condition& condition, const SimConfig& config,
                          const RunOptions& run_options, const ReplayOptions& options) {
  return GraphReplay(robot, graph, condition, config, run_options, options).run();
}

}  // namespace sg
