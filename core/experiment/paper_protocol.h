// The paper's experiments (Sec. III) as one protocol: record the crawl's graph from open-loop
// runs on flat ground, then compare open-loop and graph replay in the reference conditions
// and under each change (friction 10 %, half mass, 20 degree slope, rough terrain), and with
// servo noise on rough terrain. The paper's own numbers come along for the table; the report
// (Markdown table, JSON) is written by paper_report.h.
//
// The work is three stages of jobs (job_spec.h) on an engine (job_engine.h): the recording;
// every open-loop run, reflex-baseline run and graph replay that needs only the graph; then the
// baselines that need numbers from the flat replays (open-loop at the graph's tempo, and the noise
// row's open-loop over the measured t_T). The results are merged from the jobs' result files in a
// fixed order, so the numbers do not depend on the engine, the job count or the order the jobs ran
// in.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/experiment/graph_runs.h"
#include "core/experiment/job_engine.h"
#include "core/experiment/run_result.h"

namespace sg {

struct PaperProtocol {
  int record_executions = 100;  // the paper: 100
  double Delta = 2.0;           // the paper: 2
  double duration = 240;        // s per run (the paper: 4 minutes)
  int seeds = 5;                // runs per condition and mode (the paper: one; we show spread)
  int noise_runs = 30;          // the paper: 30 each way
  bool quick = false;
  // The condition runs use seeds first_seed, first_seed + 1, ...: 101 on, which the robustness
  // study (docs/robustness.md) kept out of every choice it made on seeds 1-5, so the table
  // reports on seeds nothing was chosen on.
  int first_seed = 101;

  static PaperProtocol full() { return {}; }
  // A smaller version for CI and a first look (docs/simulation.md).
  static PaperProtocol quick_version() { return {20, 2.0, 60, 1, 3, true}; }

  // The seed of the i-th run (0-based) of each condition and mode.
  std::uint64_t seed(int i) const { return static_cast<std::uint64_t>(first_seed + i); }
};

// The paper's numbers that are not rows of the condition list.
constexpr double kPaperNoiseOpenLoop = 1.2, kPaperNoiseGraph = 1.9, kPaperNoiseSd = 0.94;  // cm/s
constexpr double kPaperRollOpenLoop = 0.0084, kPaperRollGraph = 0.0047;                    // rad^2
constexpr double kPaperTransitionTime = 0.045;                                             // s, t_T
constexpr int kPaperNodes = 66, kPaperEdges = 158;

// One row of the paper's Sec. III-B list (cm/s).
struct PaperReference {
  std::string condition;
  std::string label;
  double open_loop;
  double graph;
};
const std::vector<PaperReference>& paper_references();  // flat, friction, mass, slope, rough

struct ConditionRuns {
  std::string condition;
  std::string label;
  std::vector<RunResult> open_loop, graph;
  // A baseline the paper does not have: open-loop played at the graph replay's own tempo
  // (measured in identical conditions), which tells a gain of tempo from a gain of correction
  // (docs/robustness.md). Not for the noise row.
  std::vector<RunResult> open_loop_at_graph_tempo;
  // The sensory-feedback baseline without a graph (Sec. IV; torso_reflex_source.h): the
  // key-frames plus torso attitude reflexes, one setting of gains for every condition, chosen
  // on seeds 1-5. Not for the noise row (it has no servo-noise version).
  std::vector<RunResult> reflex;
};

struct PaperResults {
  PaperProtocol protocol;
  std::size_t graph_nodes = 0, graph_edges = 0;
  std::unique_ptr<MotionGraph> graph;   // as recorded
  std::unique_ptr<MotionGraph> pruned;  // what the replays used
  std::vector<ConditionRuns> conditions;
  ConditionRuns noise;  // rough terrain with servo noise
  std::vector<std::unique_ptr<MotionGraph>>
      traces;                             // first seed's graph replay per condition (Fig. 4)
  double transition_time_s = 0;           // t_T measured in the flat graph replays (or the paper's)
  bool transition_time_measured = false;  // false: no flat replay completed a transition
  // The tempo of the graph replays in identical conditions (mean over the seeds; t* advance
  // per clock second), at which the open_loop_at_graph_tempo baselines play; 1 when no flat
  // replay completed.
  double graph_tempo = 1;
  bool graph_tempo_measured = false;
  // Wall time of the whole protocol and of its three stages of jobs.
  double record_wall_s = 0, runs_wall_s = 0, baselines_wall_s = 0, wall_time_s = 0;
  std::string engine = "local";
  int jobs = 1;                       // jobs at once (local, parallel)
  int jobs_ran = 0, jobs_reused = 0;  // reused: results found from an earlier invocation
  std::vector<JobFailure> failures;   // jobs that left no result (their runs count as failed)
  bool record_ok = true;
  std::string record_error;
  bool dry_run = false;  // nothing ran: the stages were printed
};

// What the jobs read: the robot and the motion as files, at paths every machine that runs a
// job sees; and the work folder (job_engine.h's layout, plus graphs/ and traces/).
struct PaperInputs {
  std::string robot_path;
  std::string motion_path;
  std::filesystem::path work_dir;
};

// Runs the protocol's jobs on the engine. Results already in the work folder from an earlier
// invocation with the same specs are reused (a restart). progress(stage, done, total).
// dry_run: the engine prints the stages it would submit; only the recording's stage and the
// ones that need no earlier numbers are printed.
PaperResults run_paper_protocol(const PaperInputs& inputs, const PaperProtocol& protocol,
                                JobEngine& engine, int jobs, const JobProgress& progress = {},
                                bool dry_run = false);

}  // namespace sg
