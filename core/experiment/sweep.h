// `sensegraph sweep`: the cross product of named parameter values (sweep_parameters.h) x
// conditions x seeds, each cell an open-loop run and a graph replay on the cell's own graph.
//
// Resumable: every run's result is its own small JSON file under the output folder, written
// atomically, and a run whose file exists (with the same settings inside) is read back instead
// of run again. So a sweep killed half way finishes the rest when restarted, and the merged
// results do not depend on the job count or the order the runs finished in.
//
//   DIR/graphs/<graph key>.json                     the graph, recorded once per combination of
//                                                   the parameters recording depends on
//   DIR/runs/open-loop/<open-loop key>.json         open-loop runs depend only on the robot and
//                                                   solver parameters, not on the graph's
//   DIR/runs/graph/<cell key>.json                  graph replays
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
  int threads = 1;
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
  double wall_time_s = 0;
};

// Throws std::invalid_argument for an unknown parameter, a value outside its range or an
// empty list; a record or run that fails (a blow-up) is kept as a failed run, never thrown.
// progress(done, total) after each run.
SweepResults run_sweep(const StudySettings& base, const Motion& motion, const SweepSpec& spec,
                       const std::filesystem::path& dir,
                       const std::function<void(int, int)>& progress = {});

// One row per cell: the axes' values, condition, seed, both runs' velocity, progress, roll
// variance, fall, tempo; the graph's decision shares.
std::string sweep_csv(const SweepResults& results);
// The spec, the cells, and per (values, condition): the mean and standard deviation over the
// seeds of both modes and the graph/open-loop ratios of the means.
nlohmann::json sweep_json(const SweepResults& results);

}  // namespace sg
