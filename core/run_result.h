// What a run measured, as the command line prints and writes it (JSON) and the experiment
// runner aggregates it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sg {

struct RunResult {
  bool ok = true;
  std::string error;            // why the run ended early (ok = false)
  std::string mode = "open-loop";
  std::string motion;
  std::string condition;
  std::uint64_t seed = 0;
  double duration_s = 0;        // simulated seconds of motion actually run
  double mean_velocity_cm_s = 0;
  double roll_variance_rad2 = 0;
  double roll_mean_rad = 0;
  double mean_torso_elevation_rad = 0;
  double mean_com_height_m = 0;
  Eigen::Vector3d com_start = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_end = Eigen::Vector3d::Zero();
  double forward_progress_m = 0;  // COM displacement along the crawl direction (+x)
  double fall_time_s = -1;        // first time the torso rolled past 60 deg (-1: never)
  double sample_period_s = 0;     // spacing of the series below
  std::vector<double> velocity_cm_s;  // v(t) per metric sample from 2T on
  std::vector<Eigen::Vector3d> com_trajectory;  // per metric sample (when kept)
  double wall_time_s = 0;

  nlohmann::json to_json(bool with_series = false) const;
  std::string summary() const;  // one line
};

}  // namespace sg
