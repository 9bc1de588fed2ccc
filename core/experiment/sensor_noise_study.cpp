#include "core/experiment/sensor_noise_study.h"

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/experiment/graph_runs.h"
#include "core/experiment/open_loop_run.h"
#include "core/graph/graph_file.h"
#include "core/graph/graph_pruning.h"
#include "core/sim/condition.h"

namespace sg {

namespace {

namespace fs = std::filesystem;
constexpr double kNoRun = std::numeric_limits<double>::quiet_NaN();

std::string noise_number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string level_key(std::optional<double> level) {
  return level ? "S=" + noise_number_text(*level) : "exact";
}

std::string level_label(std::optional<double> level) {
  if (!level) return "exact (no key)";
  if (*level == 0) return "S=0 (steps only)";
  return "S=" + noise_number_text(*level);
}

// A condition spec as part of a job id (letters, digits and . - _ = only).
std::string noise_id_part(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_' &&
        c != '=')
      c = '_';
  return out;
}

double finite_mean(const std::vector<double>& v) {
  double sum = 0;
  int n = 0;
  for (const double x : v)
    if (std::isfinite(x)) {
      sum += x;
      ++n;
    }
  return n > 0 ? sum / n : kNoRun;
}

void check_noise_spec(const SensorNoiseStudySpec& spec) {
  if (spec.levels.empty()) throw std::invalid_argument("noise-study: no noise levels");
  if (spec.conditions.empty()) throw std::invalid_argument("noise-study: no conditions");
  if (spec.seeds.empty()) throw std::invalid_argument("noise-study: no seeds");
  if (!(spec.duration > 0)) throw std::invalid_argument("noise-study: the duration must be > 0");
  if (spec.record_executions < 1 || spec.spread_periods < 1)
    throw std::invalid_argument("noise-study: executions and spread periods must be >= 1");
  for (const auto& level : spec.levels)
    if (level && !(*level >= 0 && *level <= 10))
      throw std::invalid_argument("noise-study: a noise level outside [0, 10]");
  for (const std::string& c : spec.conditions)
    if (Condition::parse(c, "noise-study condition").sensor_noise)
      throw std::invalid_argument("noise-study: condition '" + c +
                                  "' has its own sensor_noise; the levels set it");
}

// The spread of repeated readings under the level: one open-loop run on flat ground, seed 1.
RepeatedStateSpread measure_spread(const RobotModel& robot, const Motion& motion,
                                   const SensorNoiseStudySpec& spec, std::optional<double> level) {
  const SimConfig config;
  const long period_steps = std::lround(motion.period / config.dt);
  const long sample_steps = std::max(1L, std::lround(kSensorSamplePeriod / config.dt));
  constexpr int kSkip = 2;
  RepeatedStateObserver observer(robot, period_steps, sample_steps, spec.Delta, kSkip);
  RunOptions o;
  o.duration = (kSkip + spec.spread_periods) * motion.period;
  o.keep_velocity_series = false;
  o.observers = {&observer};
  run_open_loop(robot, motion, Condition::parse(with_sensor_noise("flat", level)), config, o);
  return observer.result();
}

}  // namespace

double NoiseLevelRuns::gain() const {
  return finite_mean(graph) / finite_mean(open_loop);
}

std::string with_sensor_noise(const std::string& condition, std::optional<double> level) {
  Condition c = Condition::parse(condition);
  c.sensor_noise = level;
  return c.to_string();
}

SensorNoiseStudyResults run_sensor_noise_study(const SensorNoiseInputs& in, const RobotModel& robot,
                                               const Motion& motion,
                                               const SensorNoiseStudySpec& spec,
                                               const fs::path& dir, JobEngine& engine,
                                               const JobProgress& progress, bool dry_run) {
  check_noise_spec(spec);
  if (!motion.loop) throw std::invalid_argument("noise-study: the motion must loop");
  const auto start = std::chrono::steady_clock::now();
  const fs::path graphs_dir = fs::absolute(dir / "graphs");
  fs::create_directories(graphs_dir);
  JobSpec common;
  common.robot = in.robot_path;
  common.motion = in.motion_path;
  common.duration = spec.duration;
  common.velocity_series = false;
  const auto graph_path = [&](std::optional<double> level) {
    return (graphs_dir / (level_key(level) + ".json")).string();
  };
  const auto run_id = [](const std::string& kind, const std::string& level,
                         const std::string& condition, std::uint64_t seed) {
    return kind + "__" + level + "__" + noise_id_part(condition) + "__seed" + std::to_string(seed);
  };

  // Stage 1: a recording per level and the open-loop runs; stage 2: the replays.
  JobStage first{"recordings-and-open-loop", {}}, replays{"replays", {}};
  for (const auto& level : spec.levels) {
    JobSpec r = common;
    r.id = "record__" + level_key(level);
    r.kind = JobKind::Record;
    r.graph = graph_path(level);
    r.condition = with_sensor_noise("flat", level);
    r.seed = 1;
    r.parameters = {{"record.executions", spec.record_executions}, {"state.Delta", spec.Delta}};
    first.jobs.push_back(std::move(r));
  }
  for (const std::string& condition : spec.conditions)
    for (const std::uint64_t seed : spec.seeds) {
      JobSpec o = common;
      o.id = run_id("open-loop", "any", condition, seed);
      o.kind = JobKind::OpenLoop;
      o.condition = Condition::parse(condition).to_string();
      o.seed = seed;
      first.jobs.push_back(std::move(o));
    }
  for (const auto& level : spec.levels)
    for (const std::string& condition : spec.conditions)
      for (const std::uint64_t seed : spec.seeds) {
        JobSpec g = common;
        g.id = run_id("graph", level_key(level), condition, seed);
        g.kind = JobKind::Replay;
        g.motion.clear();
        g.graph = graph_path(level);
        g.condition = with_sensor_noise(condition, level);
        g.seed = seed;
        replays.jobs.push_back(std::move(g));
      }
  const StagesOutcome done =
      run_job_stages(engine, {first, replays}, JobLayout{dir / "jobs"}, progress, dry_run);
  SensorNoiseStudyResults out;
  out.spec = spec;
  out.jobs_ran = done.ran;
  out.jobs_reused = done.reused;
  out.dry_run = dry_run;
  for (const JobFailure& f : done.failures) out.failed_jobs.push_back(f.id + ": " + f.log.string());
  if (dry_run) return out;

  const auto velocity = [](const std::optional<JobResult>& r) {
    return r && r->run.ok ? r->run.mean_velocity_cm_s : kNoRun;
  };
  const std::size_t levels = spec.levels.size(), seeds = spec.seeds.size();
  for (std::size_t l = 0; l < levels; ++l) {
    NoiseLevelResult level;
    level.level = spec.levels[l];
    level.label = level_label(level.level);
    const std::optional<JobResult>& rec = done.results[0][l];
    level.record_ok = rec && rec->ok;
    level.record_error = !rec ? "the recording left no result" : rec->error;
    if (rec) {
      level.nodes = rec->nodes;
      level.edges = rec->edges;
      // A graph grown past what the graph reader accepts (64 MiB) was recorded but cannot be
      // replayed: that is a result of the study, not an error of it.
      try {
        const MotionGraph pruned = prune(load_graph(graph_path(level.level)));
        level.pruned_nodes = pruned.node_count();
        level.pruned_edges = pruned.edge_count();
      } catch (const std::exception& e) {
        level.graph_error = e.what();
      }
    }
    level.spread = measure_spread(robot, motion, spec, level.level);
    for (std::size_t c = 0; c < spec.conditions.size(); ++c) {
      NoiseLevelRuns runs;
      runs.condition = spec.conditions[c];
      for (std::size_t s = 0; s < seeds; ++s) {
        runs.open_loop.push_back(velocity(done.results[0][levels + c * seeds + s]));
        runs.graph.push_back(
            level.record_ok
                ? velocity(done.results[1][(l * spec.conditions.size() + c) * seeds + s])
                : kNoRun);
        runs.open_loop_failed += std::isfinite(runs.open_loop.back()) ? 0 : 1;
        runs.graph_failed += std::isfinite(runs.graph.back()) ? 0 : 1;
      }
      level.runs.push_back(std::move(runs));
    }
    out.levels.push_back(std::move(level));
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::string sensor_noise_table(const SensorNoiseStudyResults& results) {
  std::string t =
      "| sensor noise | nodes | edges | pruned nodes | pruned edges | encoder spread "
      "(sigma) | FSR spread (sigma) | same state beyond Delta |";
  std::string rule = "|---|---:|---:|---:|---:|---:|---:|---:|";
  for (const std::string& c : results.spec.conditions) {
    t += " " + c + " open-loop cm/s | " + c + " graph cm/s | " + c + " gain |";
    rule += "---:|---:|---:|";
  }
  t += "\n" + rule + "\n";
  char buf[256];
  for (const NoiseLevelResult& l : results.levels) {
    const RepeatedStateSpread& s = l.spread;
    std::snprintf(buf, sizeof buf,
                  "| %s | %zu | %zu | %zu | %zu | %.2f (true %.2f) | %.2f (true %.2f) | %.1f %% "
                  "(true %.1f %%) |",
                  l.label.c_str(), l.nodes, l.edges, l.pruned_nodes, l.pruned_edges,
                  s.encoder_reading, s.encoder_true, s.fsr_reading, s.fsr_true,
                  100 * s.beyond_delta_reading, 100 * s.beyond_delta_true);
    t += buf;

    for (const NoiseLevelRuns& r : l.runs) {
      std::snprintf(
          buf, sizeof buf, " %.2f | %.2f%s | %.2f |", finite_mean(r.open_loop),
          finite_mean(r.graph),
          r.graph_failed ? (" (" + std::to_string(r.graph_failed) + " failed)").c_str() : "",
          r.gain());
      t += buf;
    }
    t += "\n";
  }
  // Notes after the table, so that its columns stay aligned.
  for (const NoiseLevelResult& l : results.levels) {
    if (!l.record_ok) t += "\n" + l.label + ": recording failed: " + l.record_error + "\n";
    if (!l.graph_error.empty())
      t += "\n" + l.label + ": no replay, the graph does not load: " + l.graph_error + "\n";
  }
  return t;
}

nlohmann::json sensor_noise_json(const SensorNoiseStudyResults& results) {
  const auto numbers = [](const std::vector<double>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const double x : v) a.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json());
    return a;
  };
  const auto finite = [](double x) {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
  };
  nlohmann::json j;
  const SensorNoiseStudySpec& spec = results.spec;
  j["spec"] = {{"conditions", spec.conditions}, {"seeds", spec.seeds},
               {"duration_s", spec.duration},   {"record_executions", spec.record_executions},
               {"Delta", spec.Delta},           {"spread_periods", spec.spread_periods}};
  nlohmann::json levels = nlohmann::json::array();
  for (const NoiseLevelResult& l : results.levels) {
    const RepeatedStateSpread& s = l.spread;
    nlohmann::json runs = nlohmann::json::array();
    for (const NoiseLevelRuns& r : l.runs)
      runs.push_back({{"condition", r.condition},
                      {"open_loop_v_cm_s", numbers(r.open_loop)},
                      {"graph_v_cm_s", numbers(r.graph)},
                      {"open_loop_mean_cm_s", finite(finite_mean(r.open_loop))},
                      {"graph_mean_cm_s", finite(finite_mean(r.graph))},
                      {"gain", finite(r.gain())}});
    levels.push_back({{"sensor_noise", l.level ? nlohmann::json(*l.level) : nlohmann::json()},
                      {"label", l.label},
                      {"record_ok", l.record_ok},
                      {"record_error", l.record_error},
                      {"graph_error", l.graph_error},
                      {"nodes", l.nodes},
                      {"edges", l.edges},
                      {"pruned_nodes", l.pruned_nodes},
                      {"pruned_edges", l.pruned_edges},
                      {"spread",
                       {{"encoder_reading_sigmas", s.encoder_reading},
                        {"encoder_true_sigmas", s.encoder_true},
                        {"fsr_reading_sigmas", s.fsr_reading},
                        {"fsr_true_sigmas", s.fsr_true},
                        {"beyond_delta_reading", s.beyond_delta_reading},
                        {"beyond_delta_true", s.beyond_delta_true},
                        {"pairs", s.pairs}}},
                      {"runs", runs}});
  }
  j["levels"] = levels;
  j["failed_jobs"] = results.failed_jobs;
  j["wall_time_s"] = results.wall_time_s;
  return j;
}

}  // namespace sg
