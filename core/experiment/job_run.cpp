#include "core/experiment/job_run.h"

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/experiment/graph_runs.h"
#include "core/experiment/open_loop_run.h"
#include "core/experiment/sweep_parameters.h"
#include "core/graph/graph_file.h"
#include "core/graph/graph_pruning.h"
#include "core/robot/robot_loader.h"
#include "core/sim/condition.h"
#include "keyframes/io/atomic_file.h"
#include "keyframes/motion_file.h"

namespace sg {

namespace {

constexpr std::string_view kResultFormat = "sensegraph-job-result";
constexpr int kResultVersion = 1;

StudySettings settings_for(const JobSpec& spec) {
  StudySettings s;
  s.robot = load_robot(spec.robot);
  s.config.seed = spec.seed;
  for (const auto& [name, value] : spec.parameters)
    find_sweep_parameter(name)->set(s, value);  // names are checked when a spec is read
  return s;
}

RunOptions run_options_for(const JobSpec& spec) {
  RunOptions o;
  o.duration = spec.duration;
  o.keep_velocity_series = spec.velocity_series;
  if (spec.transition_time) o.transition_time = *spec.transition_time;
  o.noise_seed = spec.seed;
  return o;
}

RunOptions run_options_for(const JobSpec& spec, const StudySettings& s) {
  RunOptions o = run_options_for(spec);
  o.eta = s.eta;
  return o;
}

}  // namespace

JobResult run_job(const JobSpec& spec) {
  const auto start = std::chrono::steady_clock::now();
  JobResult out;
  out.spec = spec;
  const StudySettings s = settings_for(spec);
  const Condition condition = Condition::parse(spec.condition, "condition");
  switch (spec.kind) {
    case JobKind::Record: {
      const Motion motion = load_motion(spec.motion, s.robot.joint_limits());
      const RecordResult rec = record_graph(s.robot, motion, condition, s.config, s.record);
      save_graph(*rec.graph, spec.graph);
      out.ok = rec.ok;
      out.error = rec.error;
      out.nodes = rec.graph->node_count();
      out.edges = rec.graph->edge_count();
      break;
    }
    case JobKind::OpenLoop: {
      const Motion motion = load_motion(spec.motion, s.robot.joint_limits());
      RunOptions o = run_options_for(spec, s);
      o.tempo = s.open_loop_tempo;
      out.run = run_open_loop(s.robot, motion, condition, s.config, o);
      break;
    }
    case JobKind::Reflex: {
      const Motion motion = load_motion(spec.motion, s.robot.joint_limits());
      RunOptions o = run_options_for(spec, s);
      o.reflex = s.reflex;
      out.run = run_open_loop(s.robot, motion, condition, s.config, o);
      break;
    }
    case JobKind::Replay: {
      const MotionGraph loaded =
          load_graph_for_robot(spec.graph, s.robot.joint_names(), s.robot.fsr_names());
      const MotionGraph graph = s.pruned ? prune_unless_pruned(loaded) : loaded;
      ReplayOptions o = s.replay;
      o.keep_trace = !spec.trace.empty();
      o.noise_seed = spec.seed;
      ReplayResult r =
          replay_graph(s.robot, graph, condition, s.config, run_options_for(spec, s), o);
      if (r.trace && !spec.trace.empty()) save_graph(*r.trace, spec.trace);
      out.run = std::move(r.run);
      break;
    }
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::string job_result_text(const JobResult& r) {
  nlohmann::ordered_json j;
  j["format"] = kResultFormat;
  j["version"] = kResultVersion;
  j["spec"] = job_spec_json(r.spec);
  j["ok"] = r.ok;
  if (!r.ok) j["error"] = r.error;
  j["wall_time_s"] = r.wall_time_s;
  if (r.spec.kind == JobKind::Record) {
    j["nodes"] = r.nodes;
    j["edges"] = r.edges;
  } else {
    nlohmann::json run = r.run.to_json(false);
    if (r.spec.velocity_series) {
      run["sample_period_s"] = r.run.sample_period_s;
      run["velocity_cm_s"] = r.run.velocity_cm_s;
    }
    j["run"] = std::move(run);
  }
  return j.dump(1) + "\n";
}

void write_job_result(const JobResult& result, const std::filesystem::path& path) {
  write_file_atomically(path.string(), job_result_text(result));
}

std::optional<JobResult> read_job_result(const std::filesystem::path& path, const JobSpec& spec) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("format").get<std::string>() != kResultFormat ||
        j.at("version").get<int>() != kResultVersion || j.at("spec") != job_spec_json(spec))
      return std::nullopt;
    JobResult r;
    r.spec = spec;
    r.ok = j.at("ok").get<bool>();
    if (!r.ok) r.error = j.at("error").get<std::string>();
    r.wall_time_s = j.at("wall_time_s").get<double>();
    if (spec.kind == JobKind::Record) {
      r.nodes = j.at("nodes").get<std::size_t>();
      r.edges = j.at("edges").get<std::size_t>();
    } else {
      r.run = RunResult::from_json(j.at("run"));
    }
    return r;
  } catch (const std::exception&) {
    return std::nullopt;  // cut short, or not ours: run it again
  }
}

}  // namespace sg
