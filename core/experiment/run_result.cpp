#include "core/experiment/run_result.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/experiment/metrics.h"

namespace sg {

void GraphReplayStats::set_decisions(const DecisionCounts& counts, const GraphMetadata& metadata) {
  decisions_per_branch = counts.per_branch;
  for (std::size_t b = 0; b < kDecisionBranchCount; ++b)
    mean_distance_per_branch[b] =
        counts.per_branch[b] > 0
            ? counts.distance_sum[b] / static_cast<double>(counts.per_branch[b])
            : 0.0;
  decisions_per_channel_kind = {};
  channel_names.clear();
  decisions_per_channel = counts.per_axis;
  for (std::size_t a = 0; a < counts.per_axis.size(); ++a) {
    const StateChannel c = state_channel(metadata, a);
    channel_names.push_back(c.name);
    decisions_per_channel_kind[static_cast<std::size_t>(c.kind)] += counts.per_axis[a];
  }
}

namespace {

nlohmann::json decisions_json(const GraphReplayStats& g) {
  nlohmann::json branches, distances, kinds, channels;
  for (std::size_t b = 0; b < kDecisionBranchCount; ++b) {
    const char* name = to_string(static_cast<DecisionBranch>(b));
    branches[name] = g.decisions_per_branch[b];
    distances[name] = g.mean_distance_per_branch[b];
  }
  for (std::size_t k = 0; k < kChannelKindCount; ++k)
    kinds[to_string(static_cast<ChannelKind>(k))] = g.decisions_per_channel_kind[k];
  for (std::size_t a = 0; a < g.channel_names.size() && a < g.decisions_per_channel.size(); ++a)
    channels[g.channel_names[a]] = g.decisions_per_channel[a];
  return {{"per_branch", branches},
          {"mean_distance_per_branch", distances},
          {"per_channel_kind", kinds},
          {"per_channel", channels}};
}

}  // namespace

nlohmann::json RunResult::to_json(bool with_series) const {
  nlohmann::json j;
  j["ok"] = ok;
  if (!ok) j["error"] = error;
  j["mode"] = mode;
  j["motion"] = motion;
  j["condition"] = condition;
  j["seed"] = seed;
  j["duration_s"] = duration_s;
  j["tempo"] = tempo;
  j["mean_velocity_cm_s"] = mean_velocity_cm_s;
  j["velocity_measured"] = velocity_measured;
  j["roll_variance_rad2"] = roll_variance_rad2;
  j["roll_mean_rad"] = roll_mean_rad;
  j["mean_torso_elevation_rad"] = mean_torso_elevation_rad;
  j["mean_com_height_m"] = mean_com_height_m;
  j["com_start_m"] = {com_start.x(), com_start.y(), com_start.z()};
  j["com_end_m"] = {com_end.x(), com_end.y(), com_end.z()};
  j["forward_progress_m"] = forward_progress_m;
  j["heading_change_rad"] = heading_change_rad;
  j["final_torso_elevation_rad"] = final_torso_elevation_rad;
  j["final_torso_front_z"] = final_torso_front_z;
  j["fall_time_s"] = fall_time_s;
  j["wall_time_s"] = wall_time_s;
  if (graph.present) {
    j["visited_nodes"] = graph.visited_offline_nodes;
    j["new_states"] = graph.new_states;
    j["graph"] = {{"offline_nodes", graph.offline_nodes},
                  {"visited_offline_nodes", graph.visited_offline_nodes},
                  {"new_states", graph.new_states},
                  {"edge_commands", graph.edge_commands},
                  {"reach_commands", graph.reach_commands},
                  {"hold_commands", graph.hold_commands},
                  {"stalled_edges", graph.stalled_edges},
                  {"mean_transition_time_s", graph.mean_transition_time_s},
                  {"decisions", decisions_json(graph)}};
  }
  if (disturbance.present) {
    const DisturbanceStats& d = disturbance;
    j["disturbance"] = {{"event_time_s", d.event_time_s},
                        {"recovery_measured", d.recovery_measured},
                        {"recovered", d.recovered},
                        {"recovery_time_s", d.recovery_time_s},
                        {"max_distance", d.max_distance},
                        {"known_fraction_before", d.known_fraction_before},
                        {"tipped_over", d.tipped_over},
                        {"tip_time_s", d.tip_time_s},
                        {"peak_fsr_force_n", d.peak_fsr_force_n},
                        {"peak_joint_torque_nm", d.peak_joint_torque_nm},
                        {"peak_fsr_force_before_n", d.peak_fsr_force_before_n},
                        {"peak_joint_torque_before_nm", d.peak_joint_torque_before_nm}};
  }
  if (with_series) {
    j["sample_period_s"] = sample_period_s;
    j["velocity_cm_s"] = velocity_cm_s;
    nlohmann::json traj = nlohmann::json::array();
    for (const Eigen::Vector3d& p : com_trajectory) traj.push_back({p.x(), p.y(), p.z()});
    j["com_trajectory_m"] = traj;
    j["torso_roll_rad"] = torso_roll_rad;
    j["torso_heading_rad"] = torso_heading_rad;
  }
  return j;
}

RunResult RunResult::from_json(const nlohmann::json& j) {
  RunResult r;
  const auto vec3 = [](const nlohmann::json& a) {
    return Eigen::Vector3d(a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>());
  };
  r.ok = j.at("ok").get<bool>();
  if (!r.ok) r.error = j.at("error").get<std::string>();
  r.mode = j.at("mode").get<std::string>();
  r.motion = j.at("motion").get<std::string>();
  r.condition = j.at("condition").get<std::string>();
  r.seed = j.at("seed").get<std::uint64_t>();
  r.duration_s = j.at("duration_s").get<double>();
  r.tempo = j.at("tempo").get<double>();
  r.mean_velocity_cm_s = j.at("mean_velocity_cm_s").get<double>();
  r.velocity_measured = j.at("velocity_measured").get<bool>();
  r.roll_variance_rad2 = j.at("roll_variance_rad2").get<double>();
  r.roll_mean_rad = j.at("roll_mean_rad").get<double>();
  r.mean_torso_elevation_rad = j.at("mean_torso_elevation_rad").get<double>();
  r.mean_com_height_m = j.at("mean_com_height_m").get<double>();
  r.com_start = vec3(j.at("com_start_m"));
  r.com_end = vec3(j.at("com_end_m"));
  r.forward_progress_m = j.at("forward_progress_m").get<double>();
  r.heading_change_rad = j.at("heading_change_rad").get<double>();
  r.final_torso_elevation_rad = j.at("final_torso_elevation_rad").get<double>();
  r.final_torso_front_z = j.at("final_torso_front_z").get<double>();
  r.fall_time_s = j.at("fall_time_s").get<double>();
  r.wall_time_s = j.at("wall_time_s").get<double>();
  if (const auto g = j.find("graph"); g != j.end()) {
    GraphReplayStats& s = r.graph;
    s.present = true;
    s.offline_nodes = g->at("offline_nodes").get<long>();
    s.visited_offline_nodes = g->at("visited_offline_nodes").get<long>();
    s.new_states = g->at("new_states").get<long>();
    s.edge_commands = g->at("edge_commands").get<long>();
    s.reach_commands = g->at("reach_commands").get<long>();
    s.hold_commands = g->at("hold_commands").get<long>();
    s.stalled_edges = g->at("stalled_edges").get<long>();
    s.mean_transition_time_s = g->at("mean_transition_time_s").get<double>();
    const nlohmann::json& d = g->at("decisions");
    for (std::size_t b = 0; b < kDecisionBranchCount; ++b) {
      const char* name = to_string(static_cast<DecisionBranch>(b));
      s.decisions_per_branch[b] = d.at("per_branch").at(name).get<std::int64_t>();
      s.mean_distance_per_branch[b] = d.at("mean_distance_per_branch").at(name).get<double>();
    }
    for (std::size_t k = 0; k < kChannelKindCount; ++k)
      s.decisions_per_channel_kind[k] =
          d.at("per_channel_kind").at(to_string(static_cast<ChannelKind>(k))).get<std::int64_t>();
    for (const auto& [name, count] : d.at("per_channel").items()) {
      s.channel_names.push_back(name);
      s.decisions_per_channel.push_back(count.get<std::int64_t>());
    }
  }
  if (const auto dj = j.find("disturbance"); dj != j.end()) {
    DisturbanceStats& d = r.disturbance;
    d.present = true;
    d.event_time_s = dj->at("event_time_s").get<double>();
    d.recovery_measured = dj->at("recovery_measured").get<bool>();
    d.recovered = dj->at("recovered").get<bool>();
    d.recovery_time_s = dj->at("recovery_time_s").get<double>();
    d.max_distance = dj->at("max_distance").get<double>();
    // NaN is written as null.
    const nlohmann::json& kf = dj->at("known_fraction_before");
    d.known_fraction_before = kf.is_null() ? NAN : kf.get<double>();
    d.tipped_over = dj->at("tipped_over").get<bool>();
    d.tip_time_s = dj->at("tip_time_s").get<double>();
    d.peak_fsr_force_n = dj->at("peak_fsr_force_n").get<double>();
    d.peak_joint_torque_nm = dj->at("peak_joint_torque_nm").get<double>();
    d.peak_fsr_force_before_n = dj->at("peak_fsr_force_before_n").get<double>();
    d.peak_joint_torque_before_nm = dj->at("peak_joint_torque_before_nm").get<double>();
  }
  if (const auto p = j.find("sample_period_s"); p != j.end()) r.sample_period_s = p->get<double>();
  if (const auto v = j.find("velocity_cm_s"); v != j.end())
    r.velocity_cm_s = v->get<std::vector<double>>();
  if (const auto t = j.find("com_trajectory_m"); t != j.end())
    for (const nlohmann::json& p : *t) r.com_trajectory.push_back(vec3(p));
  if (const auto roll = j.find("torso_roll_rad"); roll != j.end())
    r.torso_roll_rad = roll->get<std::vector<double>>();
  if (const auto h = j.find("torso_heading_rad"); h != j.end())
    r.torso_heading_rad = h->get<std::vector<double>>();
  return r;
}

std::string RunResult::summary() const {
  char buf[512];
  if (!ok) {
    std::snprintf(buf, sizeof buf, "%s %s [%s] seed %llu: FAILED after %.1f s: %s", mode.c_str(),
                  motion.c_str(), condition.c_str(), static_cast<unsigned long long>(seed),
                  duration_s, error.c_str());
  } else {
    char velocity[64];
    if (velocity_measured)
      std::snprintf(velocity, sizeof velocity, "%.2f cm/s", mean_velocity_cm_s);
    else
      std::snprintf(velocity, sizeof velocity, "n/a (v(t) needs 2T = %.0f s)", 2 * kVelocityWindow);
    std::snprintf(buf, sizeof buf,
                  "%s %s [%s] seed %llu: %.1f s, mean velocity %s, forward %.2f m, roll "
                  "variance %.4f rad^2%s",
                  mode.c_str(), motion.c_str(), condition.c_str(),
                  static_cast<unsigned long long>(seed), duration_s, velocity, forward_progress_m,
                  roll_variance_rad2, fall_time_s >= 0 ? ", FELL OVER" : "");
  }
  return buf;
}

}  // namespace sg
