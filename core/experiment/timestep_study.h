// The convergence study that chose the simulation's time step, QuickStep iterations and
// over-relaxation (issue 12; docs/simulation.md "Time step and iterations"). Every setting runs
// the same experiments: open-loop crawls on each condition and seed (mean velocity v, roll
// variance, forward progress, CPU time), the graph recorded on flat ground per seed (nodes
// and edges, full and pruned) and the kneeling robot's physical checks. Each is compared with the
// finest setting, the first one; the cheapest setting within the stated tolerance and passing every
// physical check is the candidate.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/experiment/kneeling_checks.h"
#include "core/robot/robot_model.h"
#include "keyframes/motion.h"

namespace sg {

struct SolverSetting {
  double dt = 0.001;  // s
  int iterations = 20;
  double over_relaxation = 1.3;
  std::string label() const;  // "dt 1 ms, 20 it, w 1.3"
  // QuickStep sweeps per simulated millisecond: the cost, nearly.
  double sweeps_per_ms() const { return iterations * 1e-3 / dt; }
};

struct TimestepStudyOptions {
  std::vector<SolverSetting> settings;  // the first is the reference, the finest
  std::vector<std::string> conditions{"flat", "rough"};
  // Not the protocol's seeds (1, 2, 3): the setting is chosen on runs the protocol's table
  // does not report.
  std::vector<std::uint64_t> seeds{101, 102, 103};
  int record_seeds = 3;        // the graph is recorded on the first this many seeds
  double duration = 60;        // s of crawl per open-loop run
  int record_executions = 20;  // periods of the graph recorded on flat ground (as --quick)
  int threads = 1;
};

// What a setting may differ from the reference by, each relative to the reference's value. On
// rough terrain one seed's crawl differs from another's by far more than these (the robot
// gets stuck on a tile or not), so a difference of means also counts only when it exceeds
// twice its standard error over the seeds: a difference the seeds' scatter explains is not
// evidence against a setting.
struct StudyTolerance {
  double velocity = 0.05;       // mean v per condition
  double roll_variance = 0.25;  // mean roll variance per condition
  double graph_nodes = 0.15;    // pruned graph's nodes
};

struct StudyConditionRuns {
  std::string condition;
  double velocity_mean = 0, velocity_min = 0, velocity_max = 0;  // cm/s, over seeds
  double velocity_se = 0;                               // standard error of the mean over seeds
  double roll_variance_mean = 0, roll_variance_se = 0;  // rad^2
  double progress_mean = 0;                             // m along +x
  int failed = 0;                                       // runs that ended early
};

struct SettingResult {
  SolverSetting setting;
  std::vector<StudyConditionRuns> conditions;  // in options.conditions' order
  bool graph_recorded = false;                 // on every seed
  std::string graph_note;                      // why not, when not
  // Means over the seeds' recordings.
  double graph_nodes = 0, graph_edges = 0, pruned_nodes = 0, pruned_edges = 0;
  KneelingChecks checks;
  double real_time_factor = 0;  // simulated s per CPU s over its open-loop runs (one core)
};

struct TimestepStudy {
  TimestepStudyOptions options;
  std::vector<SettingResult> results;  // in options.settings' order
};

// Runs every setting's experiments, spread over options.threads threads; progress(done, total)
// after each job.
TimestepStudy run_timestep_study(const RobotModel& robot, const Motion& motion,
                                 const TimestepStudyOptions& options,
                                 const std::function<void(int, int)>& progress = {});

// How `row` departs from `reference` beyond `tolerance`, and which physical checks it fails:
// one line each, empty for a setting that is within tolerance.
std::vector<std::string> study_deviations(const SettingResult& row, const SettingResult& reference,
                                          const StudyTolerance& tolerance);

// The cheapest setting (fewest sweeps per ms, then the larger dt) with no deviations; -1 when
// none is.
int cheapest_within_tolerance(const TimestepStudy& study, const StudyTolerance& tolerance);

// The table of docs/simulation.md, and the whole study as JSON text.
std::string timestep_study_markdown(const TimestepStudy& study, const StudyTolerance& tolerance);
std::string timestep_study_json(const TimestepStudy& study, const StudyTolerance& tolerance);

}  // namespace sg
