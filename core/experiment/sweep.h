// `sensegraph sweep`: the cross product of named parameter values (sweep_parameters.h) x
// conditions x seeds, each cell an open-loop run and a graph replay on the cell's own graph.
//
// Every recording and run is a job (job_spec.h) on an engine (job_engine.h): this machine's
// threads, Slurm or GNU parallel. Resumable: every job's result is its own file, written
// atomically, and a job whose result exists (of the same spec) is read back instead of run
// again. So a sweep killed half way finishes the rest when restarted, and the merged results do
// not depend on the engine, the job count or the order the jobs finished in.
//
//   DIR/graphs/<graph key>.json       the graph, recorded once per combination of the
//                                     parameters recording depends on (and per condition
//                                     with record.under_condition)
//   DIR/jobs/specs, results, logs     one file each per job: record__<graph key>,
//                                     open-loop__<key>__<condition>__seed<N> (open-loop runs
//                                     depend only on the robot and open-loop parameters),
//                                     graph__<cell key>__<condition>__seed<N>
//
// Each graph is recorded like the paper protocol's: flat ground, seed 1, the settings'
// executions. Under servo noise the open-loop baseline's transitions last the paper's
// t_T = 45 ms (the protocol measures t_T; a sweep cell has no flat replay to measure it on).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/experiment/job_engine.h"
#include "core/experiment/sweep_parameters.h"
#include "keyframes/motion.h"

namespace sg {

struct SweepAxis {
  std::string name;  // a sweep_parameters() name
  std::vector<double> values;
};

struct SweepSpec {
  std::vector<SweepAxis> axes;
  std::vector<std::string> conditions;  // Condition specs, e.g. "flat", "slope=20", "rough,noise"
  std::vector<std::uint64_t> seeds;
  double duration = 240;  // s per run
};

// The robot and the motion as files, at paths every machine that runs a job sees.
struct SweepInputs {
  std::string robot_path;
  std::string motion_path;
};

// What a sweep keeps of one run.
struct SweepRun {
  bool ok = true;
  std::string error;
  double mean_velocity_cm_s = 0;
  double forward_progress_m = 0;
  double roll_variance_rad2 = 0;
  double heading_change_rad = 0;  // how far the crawl turned (left +)
  bool fell = false;
  double tempo = 1;
  // Graph replays: decisions per branch (DecisionBranch order) and per channel kind.
  std::array<std::int64_t, 4> decisions_per_branch{};
  std::array<std::int64_t, 3> decisions_per_channel_kind{};
};

struct SweepCell {
  std::vector<double> values;  // one per axis
  std::string condition;
  std::uint64_t seed = 0;
  SweepRun open_loop, graph;
};

struct SweepResults {
  SweepSpec spec;
  std::vector<SweepCell> cells;  // axes' values (first axis slowest), then condition, then seed
  int runs_done = 0;             // run in this invocation (graphs recorded included)
  int runs_reused = 0;           // read back from an earlier invocation
  std::vector<std::string> failed_jobs;  // "id: log" of the jobs that left no result
  double wall_time_s = 0;
  bool dry_run = false;
};

// Throws std::invalid_argument for an unknown parameter, a value outside its range or an
// empty list, before anything is written; a record or run that fails (a blow-up, or a job that
// left no result) is kept as a failed run, never thrown. progress(stage, done, total).
SweepResults run_sweep(const SweepInputs& inputs, const SweepSpec& spec,
                       const std::filesystem::path& dir, JobEngine& engine,
                       const JobProgress& progress = {}, bool dry_run = false);

// One row per cell: the axes' values, condition, seed, both runs' velocity, progress, roll
// variance, fall, tempo; the graph's decision shares.
std::string sweep_csv(const SweepResults& results);
// The spec, the cells, and per (values, condition): the mean and standard deviation over the
// seeds of both modes and the graph/open-loop ratios of the means.
nlohmann::json sweep_json(const SweepResults& results);

}  // namespace sg
