// What a run measured, as the command line prints and writes it (JSON) and the experiment
// runner aggregates it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
// The declarations only: the full header costs seconds of compile time in every includer.
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/graph/decision.h"

namespace sg {

// What a graph replay adds (Sec. II-B and the Fig. 4 bookkeeping).
struct GraphReplayStats {
  bool present = false;
  long offline_nodes = 0;
  long visited_offline_nodes = 0;  // offline nodes the replay passed through
  long new_states = 0;             // online-only nodes: states that matched no offline node
  long edge_commands = 0;          // inside Delta: heaviest edge taken
  long reach_commands = 0;         // outside Delta: reach the nearest later node over T_C
  long hold_commands = 0;          // no node satisfied the time rule
  long stalled_edges = 0;          // edge commands after which the robot was still in the tail node
  double mean_transition_time_s = 0;  // t_T
  // Every decision by branch (DecisionBranch order: edge, inside-no-edge, reach, hold), the
  // mean distance to the nearest node per branch (normalised units, Delta is the threshold),
  // and by the channel that set that distance: per kind (joint, force, time) and per
  // channel (channel_names: the joints, the FSRs, then "time").
  std::array<std::int64_t, kDecisionBranchCount> decisions_per_branch{};
  std::array<double, kDecisionBranchCount> mean_distance_per_branch{};
  std::array<std::int64_t, kChannelKindCount> decisions_per_channel_kind{};
  std::vector<std::string> channel_names;
  std::vector<std::int64_t> decisions_per_channel;

  // Fills the decision fields from a player's counts.
  void set_decisions(const DecisionCounts& counts, const GraphMetadata& metadata);
};

// What a run under a disturbance (condition push=F@T or obstacle=H@X, issue 16 item 2)
// measured: DisturbanceObserver (disturbance_observer.h) fills it.
struct DisturbanceStats {
  bool present = false;
  // Motion time of the event the clocks start from: the end of the push, or the first step
  // in which the robot touched the bar. -1: it never happened (the bar was never reached).
  double event_time_s = -1;
  // Recovery: from the event until the sensory state is back within Delta of a node of the
  // graph's main cycle and stays there for one period (RecoveryClock). measured: a ruler
  // graph was given; recovered: within the run (recovery_time_s -1 otherwise).
  bool recovery_measured = false;
  bool recovered = false;
  double recovery_time_s = -1;
  double max_distance = 0;  // the largest distance to the main cycle after the event (Delta units)
  // The share of samples within Delta over the period before the event (the undisturbed
  // motion's own; NaN when not measured).
  double known_fraction_before = NAN;
  // After the event: the torso rolled past 60 deg, or lay on its back (torso_front_z > 0).
  bool tipped_over = false;
  double tip_time_s = -1;  // motion time it first did (-1: never)
  // Largest contact normal force on any one FSR (N, the physical force, no sensor filter or
  // noise) and largest servo torque magnitude (N m) in the 1 s after the event, and in the
  // 1 s before it (the undisturbed crawl's own peaks, to compare with).
  double peak_fsr_force_n = 0, peak_joint_torque_nm = 0;
  double peak_fsr_force_before_n = 0, peak_joint_torque_before_nm = 0;
};

struct RunResult {
  bool ok = true;
  std::string error;  // why the run ended early (ok = false)
  std::string mode = "open-loop";
  std::string motion;
  std::string condition;
  std::uint64_t seed = 0;
  double duration_s = 0;  // simulated seconds of motion actually run
  // Motion seconds per clock second: open-loop, the tempo K it played q(K t) at; graph
  // replay, how fast its virtual time t* advanced (GraphPlayer: PlayerStats::tempo).
  double tempo = 1.0;
  double mean_velocity_cm_s = 0;
  // v(t) exists from 2T = 8 s on; a shorter run has no mean velocity (then 0 above).
  bool velocity_measured = false;
  double roll_variance_rad2 = 0;
  double roll_mean_rad = 0;
  double mean_torso_elevation_rad = 0;
  double mean_com_height_m = 0;
  Eigen::Vector3d com_start = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_end = Eigen::Vector3d::Zero();
  double forward_progress_m = 0;  // COM displacement along the crawl direction (+x)
  double heading_change_rad = 0;  // torso heading at the end minus at the start (unwrapped)
  Eigen::VectorXd final_posture;  // encoder angles at the end
  double final_torso_elevation_rad = 0;
  double final_torso_front_z = 0;     // Simulation::torso_front_z: -1 prone, +1 on its back
  double fall_time_s = -1;            // first time the torso rolled past 60 deg (-1: never)
  double sample_period_s = 0;         // spacing of the series below
  std::vector<double> velocity_cm_s;  // v(t) per metric sample from 2T on
  std::vector<Eigen::Vector3d> com_trajectory;  // per metric sample (when kept)
  // Per metric sample with the trajectory: the torso's roll and its heading, unwrapped (the
  // turn so far), radians. Where a replay tips over or turns away, against its decisions.
  std::vector<double> torso_roll_rad, torso_heading_rad;
  double wall_time_s = 0;
  GraphReplayStats graph;
  DisturbanceStats disturbance;

  nlohmann::json to_json(bool with_series = false) const;
  // The inverse of to_json(with_series), also for a to_json(false) with "sample_period_s"
  // and "velocity_cm_s" added (results.json's runs, job results): every number comes back
  // bit for bit. The decisions per channel come back in the JSON's (name) order. Throws
  // nlohmann::json::exception when a field is missing or of the wrong type.
  static RunResult from_json(const nlohmann::json& j);
  std::string summary() const;  // one line
};

}  // namespace sg
