#include "core/experiment/sweep.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/experiment/open_loop_run.h"
#include "core/experiment/paper_protocol.h"
#include "core/experiment/parallel_runs.h"
#include "core/graph/graph_file.h"
#include "core/graph/graph_pruning.h"
#include "keyframes/io/atomic_file.h"

namespace sg {

namespace {

namespace fs = std::filesystem;

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// Which runs a parameter's value is part of.
enum class RunKind { OpenLoop, Recording, Replay };

bool part_of(SweepAffects a, RunKind run) {
  switch (run) {
    case RunKind::OpenLoop:
      return a == SweepAffects::Robot || a == SweepAffects::OpenLoop;
    case RunKind::Recording:
      return a == SweepAffects::Robot || a == SweepAffects::Graph;
    case RunKind::Replay:
      return a != SweepAffects::OpenLoop;
  }
  return true;
}

// "servo.ki=0.5,state.Delta=3" over the axes that are part of that kind of run; "defaults"
// when none is.
std::string settings_key(const SweepSpec& spec, const std::vector<double>& values, RunKind run) {
  std::string key;
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    if (!part_of(find_sweep_parameter(spec.axes[a].name)->affects, run)) continue;
    if (!key.empty()) key += ',';
    key += spec.axes[a].name + "=" + number_text(values[a]);
  }
  return key.empty() ? "defaults" : key;
}

// A file name for a key: letters, digits and . - _ = kept, the rest '_'.
std::string file_name(const std::string& key) {
  std::string s = key;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_' &&
        c != '=')
      c = '_';
  return s + ".json";
}

std::string run_key(const std::string& settings, const std::string& condition, std::uint64_t seed) {
  return settings + "__" + condition + "__seed" + std::to_string(seed);
}

StudySettings apply(const StudySettings& base, const SweepSpec& spec,
                    const std::vector<double>& values) {
  StudySettings s = base;
  for (std::size_t a = 0; a < spec.axes.size(); ++a)
    find_sweep_parameter(spec.axes[a].name)->set(s, values[a]);
  return s;
}

// The graph a cell replays: one per combination of the recording's settings, and one per
// condition too when the graph is recorded under the cell's condition.
struct GraphToRecord {
  std::vector<double> values;
  std::string condition;  // "flat" unless record.under_condition
};

std::string graph_key(const SweepSpec& spec, const std::vector<double>& values,
                      const std::string& condition) {
  const std::string settings = settings_key(spec, values, RunKind::Recording);
  return apply(StudySettings{}, spec, values).record_under_condition
             ? settings + "__recorded_under__" + condition
             : settings;
}

SweepRun sweep_run(const RunResult& r) {
  SweepRun out;
  out.ok = r.ok;
  out.error = r.error;
  out.mean_velocity_cm_s = r.mean_velocity_cm_s;
  out.forward_progress_m = r.forward_progress_m;
  out.roll_variance_rad2 = r.roll_variance_rad2;
  out.heading_change_rad = r.heading_change_rad;
  out.fell = r.fall_time_s >= 0;
  out.tempo = r.tempo;
  out.decisions_per_branch = r.graph.decisions_per_branch;
  out.decisions_per_channel_kind = r.graph.decisions_per_channel_kind;
  return out;
}

nlohmann::json run_json(const SweepRun& r) {
  return {{"ok", r.ok},
          {"error", r.error},
          {"mean_velocity_cm_s", r.mean_velocity_cm_s},
          {"forward_progress_m", r.forward_progress_m},
          {"roll_variance_rad2", r.roll_variance_rad2},
          {"heading_change_rad", r.heading_change_rad},
          {"fell", r.fell},
          {"tempo", r.tempo},
          {"decisions_per_branch", r.decisions_per_branch},
          {"decisions_per_channel_kind", r.decisions_per_channel_kind}};
}

SweepRun run_from_json(const nlohmann::json& j) {
  SweepRun r;
  r.ok = j.at("ok").get<bool>();
  r.error = j.at("error").get<std::string>();
  r.mean_velocity_cm_s = j.at("mean_velocity_cm_s").get<double>();
  r.forward_progress_m = j.at("forward_progress_m").get<double>();
  r.roll_variance_rad2 = j.at("roll_variance_rad2").get<double>();
  // Absent from cells written before it was kept (null once written back): not known.
  const auto heading = j.find("heading_change_rad");
  r.heading_change_rad = heading != j.end() && heading->is_number()
                             ? heading->get<double>()
                             : std::numeric_limits<double>::quiet_NaN();
  r.fell = j.at("fell").get<bool>();
  r.tempo = j.at("tempo").get<double>();
  r.decisions_per_branch = j.at("decisions_per_branch").get<std::array<std::int64_t, 4>>();
  r.decisions_per_channel_kind =
      j.at("decisions_per_channel_kind").get<std::array<std::int64_t, 3>>();
  return r;
}

// A run's file: what it was run with (to tell a stale file from a finished run) and the result.
struct RunFile {
  fs::path path;
  std::string key;  // settings, condition, seed and duration
};

std::optional<SweepRun> read_run(const RunFile& f) {
  std::ifstream in(f.path);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("key").get<std::string>() != f.key) return std::nullopt;
    return run_from_json(j.at("run"));
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable (not ours, or from another version): run it again
  }
}

void write_run(const RunFile& f, const SweepRun& r) {
  write_file_atomically(f.path.string(),
                        nlohmann::json{{"key", f.key}, {"run", run_json(r)}}.dump(1) + "\n");
}

SweepRun failed(const std::string& error) {
  SweepRun r;
  r.ok = false;
  r.error = error;
  return r;
}

void check(const SweepSpec& spec) {
  if (spec.conditions.empty()) throw std::invalid_argument("sweep: no conditions");
  if (spec.seeds.empty()) throw std::invalid_argument("sweep: no seeds");
  if (!(spec.duration > 0)) throw std::invalid_argument("sweep: the duration must be > 0");
  for (const SweepAxis& axis : spec.axes) {
    const SweepParameter* p = find_sweep_parameter(axis.name);
    if (!p) throw std::invalid_argument("sweep: no parameter '" + axis.name + "'");
    if (axis.values.empty())
      throw std::invalid_argument("sweep: parameter '" + axis.name + "' has no values");
    for (const double v : axis.values) {
      if (!std::isfinite(v) || v < p->min || v > p->max || (p->whole && v != std::floor(v)))
        throw std::invalid_argument("sweep: " + axis.name + "=" + number_text(v) + " is outside " +
                                    number_text(p->min) + " .. " + number_text(p->max) +
                                    (p->whole ? " (whole numbers)" : ""));
    }
  }
  for (const std::string& c : spec.conditions) Condition::parse(c, "sweep condition");
}

// Every combination of the axes' values, the first axis slowest.
std::vector<std::vector<double>> combinations(const SweepSpec& spec) {
  std::vector<std::vector<double>> out{{}};
  for (const SweepAxis& axis : spec.axes) {
    std::vector<std::vector<double>> next;
    for (const auto& prefix : out)
      for (const double v : axis.values) {
        next.push_back(prefix);
        next.back().push_back(v);
      }
    out = std::move(next);
  }
  return out;
}

struct Recorded {
  std::unique_ptr<MotionGraph> graph, pruned;
  std::string error;  // the recording failed
};

}  // namespace

SweepResults run_sweep(const StudySettings& base, const Motion& motion, const SweepSpec& spec,
                       const fs::path& dir, const std::function<void(int, int)>& progress) {
  check(spec);
  const auto start = std::chrono::steady_clock::now();
  SweepResults out;
  out.spec = spec;
  fs::create_directories(dir / "graphs");
  fs::create_directories(dir / "runs" / "open-loop");
  fs::create_directories(dir / "runs" / "graph");
  const std::string duration = "duration=" + number_text(spec.duration);
  const auto combos = combinations(spec);

  // The cells, and the recordings and open-loop runs they share.
  std::map<std::string, GraphToRecord> graph_keys;
  std::map<std::string, std::vector<double>> open_loop_keys;
  for (const auto& values : combos) {
    for (const std::string& condition : spec.conditions)
      graph_keys.emplace(
          graph_key(spec, values, condition),
          GraphToRecord{values, apply(StudySettings{}, spec, values).record_under_condition
                                    ? condition
                                    : std::string("flat")});
    open_loop_keys.emplace(settings_key(spec, values, RunKind::OpenLoop), values);
  }
  int done = 0, total = 0;
  std::mutex progress_mutex;
  const auto tick = [&] {
    std::lock_guard lock(progress_mutex);
    if (progress) progress(++done, total);
  };

  // 1. Recordings and open-loop runs (independent of each other).
  std::map<std::string, Recorded> graphs;
  std::map<std::string, SweepRun> open_loop;
  std::vector<Job<int>> jobs;
  // (Named copies of the keys and values: lambdas cannot capture structured bindings before
  // C++20's P1091, which clang 14 lacks.)
  for (const auto& entry : graph_keys) {
    const std::string key = entry.first;
    const std::vector<double> values = entry.second.values;
    const std::string condition = entry.second.condition;
    const fs::path path = dir / "graphs" / file_name(key);
    const fs::path failure = dir / "graphs" / file_name(key + ".failed");
    graphs[key];
    if (fs::exists(path) || fs::exists(failure)) continue;
    jobs.push_back([&, key, values, condition, path, failure] {
      const StudySettings s = apply(base, spec, values);
      SimConfig config = s.config;
      config.seed = 1;
      const RecordResult rec =
          record_graph(s.robot, motion, Condition::parse(condition), config, s.record);
      if (rec.ok)
        save_graph(*rec.graph, path.string());
      else
        write_file_atomically(failure.string(), nlohmann::json{{"error", rec.error}}.dump() + "\n");
      tick();
      return 1;
    });
  }
  const RunOptions run_options = [&] {
    RunOptions o;
    o.duration = spec.duration;
    o.keep_velocity_series = false;
    o.transition_time = kPaperTransitionTime;
    return o;
  }();
  for (const auto& entry : open_loop_keys)
    for (const std::string& condition : spec.conditions)
      for (const std::uint64_t seed : spec.seeds) {
        const std::vector<double>& values = entry.second;
        const std::string k = run_key(entry.first, condition, seed);
        const RunFile f{dir / "runs" / "open-loop" / file_name(k), k + "__" + duration};
        if (const auto r = read_run(f)) {
          open_loop[k] = *r;
          ++out.runs_reused;
          continue;
        }
        open_loop[k];  // the slot the job fills: the map's shape is fixed before the jobs run
        jobs.push_back([&, values, condition, seed, k, f] {
          const StudySettings s = apply(base, spec, values);
          SimConfig config = s.config;
          config.seed = seed;
          RunOptions o = run_options;
          o.noise_seed = seed;
          o.tempo = s.open_loop_tempo;
          SweepRun r;
          try {
            r = sweep_run(run_open_loop(s.robot, motion, Condition::parse(condition), config, o));
          } catch (const std::exception& e) {
            r = failed(e.what());
          }
          write_run(f, r);
          open_loop.at(k) = r;
          tick();
          return 1;
        });
      }

  // 2. Graph replays, on the graphs of step 1.
  struct GraphJob {
    std::vector<double> values;
    std::string condition;
    std::uint64_t seed;
    std::string key;
    RunFile file;
  };
  std::vector<GraphJob> replays;
  std::map<std::string, SweepRun> graph_runs;
  for (const auto& values : combos)
    for (const std::string& condition : spec.conditions)
      for (const std::uint64_t seed : spec.seeds) {
        const std::string k = run_key(settings_key(spec, values, RunKind::Replay), condition, seed);
        const RunFile f{dir / "runs" / "graph" / file_name(k), k + "__" + duration};
        if (const auto r = read_run(f)) {
          graph_runs[k] = *r;
          ++out.runs_reused;
          continue;
        }
        graph_runs[k];
        replays.push_back({values, condition, seed, k, f});
      }
  total = static_cast<int>(jobs.size() + replays.size());
  run_in_parallel<int>(jobs, spec.threads);
  out.runs_done += static_cast<int>(jobs.size());

  for (auto& [key, rec] : graphs) {
    const fs::path path = dir / "graphs" / file_name(key);
    const fs::path failure = dir / "graphs" / file_name(key + ".failed");
    if (fs::exists(path)) {
      rec.graph = std::make_unique<MotionGraph>(load_graph(path.string()));
      rec.pruned = std::make_unique<MotionGraph>(prune(*rec.graph));
    } else {
      std::ifstream in(failure);
      rec.error =
          "recording the graph failed: " + nlohmann::json::parse(in).at("error").get<std::string>();
    }
  }
  jobs.clear();
  for (const GraphJob& g : replays) {
    jobs.push_back([&, g] {
      const StudySettings s = apply(base, spec, g.values);
      const Recorded& rec = graphs.at(graph_key(spec, g.values, g.condition));
      SweepRun r;
      if (!rec.graph) {
        r = failed(rec.error);
      } else {
        SimConfig config = s.config;
        config.seed = g.seed;
        ReplayOptions o = s.replay;
        o.keep_trace = false;
        o.noise_seed = g.seed;
        try {
          r = sweep_run(replay_graph(s.robot, s.pruned ? *rec.pruned : *rec.graph,
                                     Condition::parse(g.condition), config, run_options, o)
                            .run);
        } catch (const std::exception& e) {
          r = failed(e.what());
        }
      }
      write_run(g.file, r);
      graph_runs.at(g.key) = r;
      tick();
      return 1;
    });
  }
  run_in_parallel<int>(jobs, spec.threads);
  out.runs_done += static_cast<int>(jobs.size());

  for (const auto& values : combos)
    for (const std::string& condition : spec.conditions)
      for (const std::uint64_t seed : spec.seeds) {
        SweepCell cell{values, condition, seed, {}, {}};
        cell.open_loop =
            open_loop.at(run_key(settings_key(spec, values, RunKind::OpenLoop), condition, seed));
        cell.graph =
            graph_runs.at(run_key(settings_key(spec, values, RunKind::Replay), condition, seed));
        out.cells.push_back(std::move(cell));
      }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::string sweep_csv(const SweepResults& results) {
  std::ostringstream csv;
  for (const SweepAxis& a : results.spec.axes) csv << a.name << ',';
  csv << "condition,seed,open_loop_ok,open_loop_v_cm_s,open_loop_forward_m,open_loop_roll_var,"
         "open_loop_fell,graph_ok,graph_v_cm_s,graph_forward_m,graph_roll_var,graph_fell,"
         "graph_tempo,edge,inside_no_edge,reach,hold,set_by_joint,set_by_force,set_by_time,"
         "open_loop_heading_rad,graph_heading_rad\n";
  for (const SweepCell& c : results.cells) {
    for (const double v : c.values) csv << number_text(v) << ',';
    const auto run = [&](const SweepRun& r) {
      csv << (r.ok ? 1 : 0) << ',' << number_text(r.mean_velocity_cm_s) << ','
          << number_text(r.forward_progress_m) << ',' << number_text(r.roll_variance_rad2) << ','
          << (r.fell ? 1 : 0) << ',';
    };
    csv << c.condition << ',' << c.seed << ',';
    run(c.open_loop);
    run(c.graph);
    csv << number_text(c.graph.tempo);
    for (const auto n : c.graph.decisions_per_branch) csv << ',' << n;
    for (const auto n : c.graph.decisions_per_channel_kind) csv << ',' << n;
    csv << ',' << number_text(c.open_loop.heading_change_rad) << ','
        << number_text(c.graph.heading_change_rad) << '\n';
  }
  return csv.str();
}

namespace {

struct MeanSd {
  double mean = 0, sd = 0;
  int n = 0;
};

MeanSd mean_sd(const std::vector<double>& xs) {
  MeanSd m;
  m.n = static_cast<int>(xs.size());
  if (xs.empty()) return m;
  for (const double x : xs) m.mean += x;
  m.mean /= m.n;
  if (m.n > 1) {
    double ss = 0;
    for (const double x : xs) ss += (x - m.mean) * (x - m.mean);
    m.sd = std::sqrt(ss / (m.n - 1));
  }
  return m;
}

nlohmann::json mean_sd_json(const MeanSd& m) {
  return {{"mean", m.mean}, {"sd", m.sd}, {"n", m.n}};
}

}  // namespace

nlohmann::json sweep_json(const SweepResults& results) {
  nlohmann::json axes = nlohmann::json::array();
  for (const SweepAxis& a : results.spec.axes)
    axes.push_back({{"name", a.name}, {"values", a.values}});
  nlohmann::json cells = nlohmann::json::array();
  for (const SweepCell& c : results.cells)
    cells.push_back({{"values", c.values},
                     {"condition", c.condition},
                     {"seed", c.seed},
                     {"open_loop", run_json(c.open_loop)},
                     {"graph", run_json(c.graph)}});
  // Per (values, condition), over the seeds; failed runs are left out of the means and counted.
  nlohmann::json summary = nlohmann::json::array();
  const std::size_t per_group = results.spec.seeds.size();
  for (std::size_t first = 0; first + per_group <= results.cells.size(); first += per_group) {
    std::vector<double> ov, gv, of, gf, tempo;
    int failed_runs = 0;
    for (std::size_t i = first; i < first + per_group; ++i) {
      const SweepCell& c = results.cells[i];
      if (c.open_loop.ok) {
        ov.push_back(c.open_loop.mean_velocity_cm_s);
        of.push_back(c.open_loop.forward_progress_m);
      } else {
        ++failed_runs;
      }
      if (c.graph.ok) {
        gv.push_back(c.graph.mean_velocity_cm_s);
        gf.push_back(c.graph.forward_progress_m);
        tempo.push_back(c.graph.tempo);
      } else {
        ++failed_runs;
      }
    }
    const MeanSd mov = mean_sd(ov), mgv = mean_sd(gv), mof = mean_sd(of), mgf = mean_sd(gf);
    const SweepCell& c = results.cells[first];
    summary.push_back(
        {{"values", c.values},
         {"condition", c.condition},
         {"open_loop_v_cm_s", mean_sd_json(mov)},
         {"graph_v_cm_s", mean_sd_json(mgv)},
         {"open_loop_forward_m", mean_sd_json(mof)},
         {"graph_forward_m", mean_sd_json(mgf)},
         {"graph_tempo", mean_sd_json(mean_sd(tempo))},
         {"v_ratio", mov.mean != 0 ? nlohmann::json(mgv.mean / mov.mean) : nlohmann::json()},
         {"forward_difference_m", mgf.mean - mof.mean},
         {"failed_runs", failed_runs}});
  }
  return {{"format", "sensegraph-sweep"},
          {"version", 1},
          {"axes", axes},
          {"conditions", results.spec.conditions},
          {"seeds", results.spec.seeds},
          {"duration_s", results.spec.duration},
          {"summary", summary},
          {"cells", cells},
          {"runs_done", results.runs_done},
          {"runs_reused", results.runs_reused},
          {"wall_time_s", results.wall_time_s}};
}

}  // namespace sg
