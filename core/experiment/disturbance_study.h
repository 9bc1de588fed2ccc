// `sensegraph disturbance-study` (issue 16, item 2): recovery time and damage after a push on
// the torso and after a bar across the path, open-loop against graph replay, over seeds.
// Every run is the one run loop with a DisturbanceObserver (disturbance_observer.h); the
// graph is both what replay follows and, for both modes, the ruler recovery is measured with.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/experiment/run_result.h"
#include "core/graph/motion_graph.h"
#include "core/robot/robot_model.h"
#include "keyframes/motion.h"

namespace sg {

struct DisturbanceStudySpec {
  std::vector<double> push_forces{0, 5, 10, 20, 40};  // N
  double push_time = 20;                              // s of motion
  std::vector<std::string> push_directions{"back", "left"};
  std::vector<double> obstacle_heights{0.005, 0.01, 0.02, 0.03, 0.04};  // m
  double obstacle_distance = 0.3;                                       // m ahead of the COM
  std::string base_condition = "flat";  // combined with every disturbance ("slope=10")
  std::vector<std::uint64_t> seeds{101, 102, 103, 104, 105};
  double duration = 50;         // s per run
  bool all_nodes_known = true;  // RunOptions::recovery_all_nodes
};

// One condition of the study: its spec and the x of its figure (newtons, or centimetres).
struct DisturbanceCase {
  std::string family;  // "push back", "push left", "obstacle"
  double x = 0;
  std::string condition;
};
std::vector<DisturbanceCase> disturbance_cases(const DisturbanceStudySpec& spec);

struct DisturbanceRun {
  DisturbanceCase disturbance;
  std::string mode;  // "open-loop", "graph"
  RunResult run;
};

// Per case and mode, over the seeds.
struct DisturbanceSummary {
  DisturbanceCase disturbance;
  std::string mode;
  int runs = 0, failed = 0;  // failed: blew up
  int events = 0;            // the push happened / the bar was touched
  int recovered = 0, tipped = 0;
  double mean_recovery_s = 0;                             // over the recovered runs (NaN: none)
  double median_recovery_s = 0;                           // likewise
  double mean_peak_force_n = 0, mean_peak_torque_nm = 0;  // over the runs with an event
  double mean_peak_force_before_n = 0, mean_peak_torque_before_nm = 0;
  double mean_progress_m = 0;
};

// Runs every case x mode x seed on `threads` threads (graph: pruned).
std::vector<DisturbanceRun> run_disturbance_study(const RobotModel& robot, const Motion& motion,
                                                  const MotionGraph& graph,
                                                  const DisturbanceStudySpec& spec, int threads,
                                                  const std::function<void(int, int)>& progress);

std::vector<DisturbanceSummary> summarise(const std::vector<DisturbanceRun>& runs);
std::string disturbance_runs_csv(const std::vector<DisturbanceRun>& runs);
std::string disturbance_summary_csv(const std::vector<DisturbanceSummary>& summary);
// The summary as a Markdown table (docs/future_work.md).
std::string disturbance_summary_markdown(const std::vector<DisturbanceSummary>& summary);

}  // namespace sg
