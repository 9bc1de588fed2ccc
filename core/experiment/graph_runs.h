// The simulation driving the graph of Sec. II: recording a motion's graph from open-loop runs
// (II-A) and replaying a motion through its graph (II-B), with the sensors sampled every
// sample period (2 ms, docs/interpretation.md (7)).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/experiment/disturbance_observer.h"
#include "core/experiment/graph_player_source.h"
#include "core/experiment/open_loop_run.h"
#include "core/experiment/run_meter.h"
#include "core/experiment/run_result.h"
#include "core/experiment/servo_noise.h"
#include "core/graph/graph_player.h"
#include "core/graph/motion_graph.h"
#include "core/graph/normaliser.h"
#include "core/robot/robot_model.h"
#include "core/sim/condition.h"
#include "core/sim/simulation.h"
#include "keyframes/motion.h"

namespace sg {

constexpr double kSensorSamplePeriod = 0.002;  // s (interpretation (7))

struct RecordOptions {
  int executions = 100;  // the paper recorded 100 executions
  double Delta = 2.0;    // the paper's threshold
  // Multiplies the FSR sigma of the state normalisation (the robustness study's "sigma of the
  // force channels"; 1 is the sensors' own, the paper's 3 sigma rule).
  double fsr_sigma_scale = 1.0;
  // Seconds per normalised unit of the state's time (the paper's 50 ms): a node spans
  // +-Delta * time_scale of motion time.
  double time_scale = Normaliser::kPaperTimeScale;
  // A periodic motion is recorded as one run of `executions` periods, each execution starting
  // where the previous one ended (true, interpretation (8)), or as `executions` runs of one
  // period from rest, seeds config.seed + i (false: the robustness study's hypothesis c).
  bool continuous_periodic = true;
  // Periods of a continuous periodic recording played before the recorder sees anything: the
  // crawl from rest takes its first step, and the first execution's states become the graph's
  // nodes (every later state falls within Delta of one). 0: the recording starts at rest, as
  // the paper's does (interpretation (8)); the robustness study's warm-up hypothesis.
  int warmup_periods = 0;
  double sample_period = kSensorSamplePeriod;
  double settle_time = kSettleTime;
  IndexKind index = IndexKind::KdTree;
  std::function<void(double)> progress;
  // More observers of every run, after the recorder (the app's live view, which reads
  // GraphRecording::graph()); one returning false ends the recording there.
  std::vector<RunObserver*> observers;
};

struct RecordResult {
  std::unique_ptr<MotionGraph> graph;  // never null, also when a run blew up
  bool ok = true;
  std::string error;
  bool stopped = false;  // on_sample asked to stop before the last execution ended
  double simulated_s = 0;
  double wall_time_s = 0;
};

// A periodic motion is recorded as one open-loop run from rest of `executions` periods (one
// execution = one period, interpretation (8); or, with !continuous_periodic, one run per
// period); a motion that does not loop as `executions`
// separate runs from rest with seeds config.seed, config.seed + 1, ...: the run loop with
// key-frames as the source and the GraphRecorder as an observer.
class GraphRecording {
 public:
  GraphRecording(const RobotModel& robot, const Motion& motion, const Condition& condition,
                 const SimConfig& config, const RecordOptions& options);
  // The graph so far (observers may read it during the recording).
  const MotionGraph& graph() const { return *graph_; }
  // Records; once.
  RecordResult run();

 private:
  const RobotModel& robot_;
  const Motion& motion_;
  Condition condition_;
  SimConfig config_;
  const RecordOptions& options_;
  std::unique_ptr<MotionGraph> graph_;
};

RecordResult record_graph(const RobotModel& robot, const Motion& motion, const Condition& condition,
                          const SimConfig& config, const RecordOptions& options);

// The metadata a recording on this robot and motion starts from.
GraphMetadata graph_metadata_for(const RobotModel& robot, const Motion& motion,
                                 const RecordOptions& options);

struct ReplayOptions {
  IndexKind index = IndexKind::KdTree;
  std::uint64_t noise_seed = 0;   // servo noise stream (when the condition has `noise`)
  bool keep_trace = true;         // the Fig. 4 trace graph in the result
  bool record_decisions = false;  // every Decision in the result (replay --decisions)
  // The player's other parameters (T_C, Theta, the readings of the robustness study); its
  // index, trace, decisions and sample period come from the fields above and the graph.
  PlayerParams player;
};

struct ReplayResult {
  RunResult run;                       // metrics, as for an open-loop run (mode "graph")
  std::unique_ptr<MotionGraph> trace;  // offline graph + online-only nodes (Fig. 4); may be null
  std::vector<TraceTransition> trace_transitions;  // the trace's transitions, in order
  std::vector<Decision> decisions;                 // when ReplayOptions::record_decisions
};

// Replays the (pruned or full) graph for run_options.duration seconds; the robot starts in the
// posture of the graph's first node, oriented as the recording started: the run loop with the
// GraphPlayer as the source (servo noise eta(v) on its commands under `noise`), the meter and
// run_options.observers (the app's, which read GraphReplay::player()) as observers.
class GraphReplay {
 public:
  // graph must not be empty and must outlive this.
  GraphReplay(const RobotModel& robot, const MotionGraph& graph, const Condition& condition,
              const SimConfig& config, const RunOptions& run_options,
              const ReplayOptions& options = {});
  GraphReplay(const GraphReplay&) = delete;  // the noise hook points at this
  GraphReplay& operator=(const GraphReplay&) = delete;
  const GraphPlayer& player() const { return source_->player(); }
  // Replays; once.
  ReplayResult run();

 private:
  const RobotModel& robot_;
  const MotionGraph& graph_;
  Condition condition_;
  SimConfig config_;
  const RunOptions& run_options_;
  ReplayResult out_;
  std::unique_ptr<RunMeter> meter_;
  std::unique_ptr<GraphPlayerSource> source_;
  GaussianNoise noise_;
  std::unique_ptr<RecoveryRuler> ruler_;  // under a disturbance
  std::unique_ptr<DisturbanceObserver> disturbance_;
};

ReplayResult replay_graph(const RobotModel& robot, const MotionGraph& graph,
                          const Condition& condition, const SimConfig& config,
                          const RunOptions& run_options, const ReplayOptions& options = {});

}  // namespace sg
