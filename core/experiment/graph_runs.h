// The simulation driving the graph of Sec. II: recording a motion's graph from open-loop runs
// (II-A) and replaying a motion through its graph (II-B), with the sensors sampled every
// sample period (2 ms, docs/interpretation.md (7)).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "core/sim/condition.h"
#include "core/graph/graph_player.h"
#include "core/graph/motion_graph.h"
#include "core/experiment/open_loop_run.h"
#include "core/robot/robot_model.h"
#include "core/experiment/run_result.h"
#include "core/sim/simulation.h"
#include "keyframes/motion.h"

namespace sg {

constexpr double kSensorSamplePeriod = 0.002;  // s (interpretation (7))

struct RecordOptions {
  int executions = 100;  // the paper recorded 100 executions
  double Delta = 2.0;    // the paper's threshold
  double sample_period = kSensorSamplePeriod;
  double settle_time = 1.0;
  IndexKind index = IndexKind::KdTree;
  std::function<void(double)> progress;
  // Called after every sample with the graph so far and the simulation (the app's live
  // view); returning false ends the recording there. May be empty.
  std::function<bool(const MotionGraph&, const Simulation&)> on_sample;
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
// execution = one period, interpretation (8)); a motion that does not loop as `executions`
// separate runs from rest with seeds config.seed, config.seed + 1, ...
RecordResult record_graph(const RobotModel& robot, const Motion& motion, const Condition& condition,
                          const SimConfig& config, const RecordOptions& options);

// The metadata a recording on this robot and motion starts from.
GraphMetadata graph_metadata_for(const RobotModel& robot, const Motion& motion,
                                 const RecordOptions& options);

struct ReplayOptions {
  IndexKind index = IndexKind::KdTree;
  std::uint64_t noise_seed = 0;  // servo noise stream (when the condition has `noise`)
  bool keep_trace = true;        // the Fig. 4 trace graph in the result
  // Called after every sensor sample with the simulation and the player (current command,
  // virtual time, trace); returning false ends the replay there. May be empty.
  std::function<bool(const Simulation&, const GraphPlayer&)> on_sample;
};

struct ReplayResult {
  RunResult run;                       // metrics, as for an open-loop run (mode "graph")
  std::unique_ptr<MotionGraph> trace;  // offline graph + online-only nodes (Fig. 4); may be null
};

// Replays the (pruned or full) graph for options.duration seconds; the robot starts in the
// posture of the graph's first node, oriented as the recording started.
ReplayResult replay_graph(const RobotModel& robot, const MotionGraph& graph,
                          const Condition& condition, const SimConfig& config,
                          const RunOptions& run_options, const ReplayOptions& options = {});

}  // namespace sg
