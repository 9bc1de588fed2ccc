// `sensegraph noise-study` (issue 16, item 3): how real sensors' noise changes the graph and
// the replay. For each noise level (Condition::sensor_noise, or none: the exact sensors of
// every other experiment) the crawl's graph is recorded under that noise as the paper protocol
// records it (flat ground, one continuous open-loop run of `record_executions` periods, seed
// 1), and replayed under the same noise on each condition and seed; the open-loop baseline
// runs once per condition and seed, since an open-loop run reads no sensor (its physics is
// bit-identical under any sensor noise: tests/core/test_sensor_noise.cpp). The gain is the
// mean graph velocity over the mean open-loop velocity.
//
// Beside the jobs, one open-loop run per level measures the spread of repeated readings of the
// same state against the normaliser's 3 sigma (repeated_state_spread.h).
//
//   DIR/graphs/<level>.json   the graphs          DIR/jobs/   specs, results, logs (job_engine.h)
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/experiment/job_engine.h"
#include "core/experiment/repeated_state_spread.h"
#include "core/robot/robot_model.h"
#include "keyframes/motion.h"

namespace sg {

struct SensorNoiseStudySpec {
  // nullopt: no sensor_noise key (exact readings); S: sensor_noise=S (S = 0 quantisation only).
  std::vector<std::optional<double>> levels = {std::nullopt, 0.0, 0.25, 0.5, 1.0, 2.0, 4.0};
  std::vector<std::string> conditions = {"flat", "slope=20"};  // where the replays run
  std::vector<std::uint64_t> seeds = {101, 102, 103, 104, 105};
  double duration = 60;  // s per run
  int record_executions = 100;
  double Delta = 2.0;
  int spread_periods = 20;  // periods of the spread run (after 2 from rest)
};

struct SensorNoiseInputs {
  std::string robot_path, motion_path;  // absolute: what the jobs read
};

struct NoiseLevelRuns {
  std::string condition;          // the terrain's spec, without the sensor noise
  std::vector<double> open_loop;  // cm/s per seed (NaN: failed)
  std::vector<double> graph;      // cm/s per seed (NaN: failed)
  int graph_failed = 0, open_loop_failed = 0;
  double gain() const;  // mean graph / mean open-loop over the runs that completed
};

struct NoiseLevelResult {
  std::optional<double> level;
  std::string label;  // "exact", "S=0 (steps only)", "S=0.5"
  bool record_ok = false;
  std::string record_error;
  std::string graph_error;  // the recorded graph would not load (too large), so no replay ran
  std::size_t nodes = 0, edges = 0, pruned_nodes = 0, pruned_edges = 0;
  RepeatedStateSpread spread;
  std::vector<NoiseLevelRuns> runs;  // one per spec condition
};

struct SensorNoiseStudyResults {
  SensorNoiseStudySpec spec;
  std::vector<NoiseLevelResult> levels;
  std::vector<std::string> failed_jobs;
  int jobs_ran = 0, jobs_reused = 0;
  double wall_time_s = 0;
  bool dry_run = false;
};

// A condition with the level's sensor noise added: ("slope=20", 0.5) ->
// "slope=20,sensor_noise=0.5".
std::string with_sensor_noise(const std::string& condition, std::optional<double> level);

// Throws std::invalid_argument for an empty list, a level outside [0, 10], a condition that
// does not parse or carries its own sensor_noise; a failed run is kept as failed, not thrown.
SensorNoiseStudyResults run_sensor_noise_study(const SensorNoiseInputs& inputs,
                                               const RobotModel& robot, const Motion& motion,
                                               const SensorNoiseStudySpec& spec,
                                               const std::filesystem::path& dir, JobEngine& engine,
                                               const JobProgress& progress = {},
                                               bool dry_run = false);

std::string sensor_noise_table(const SensorNoiseStudyResults& results);  // Markdown
nlohmann::json sensor_noise_json(const SensorNoiseStudyResults& results);

}  // namespace sg
