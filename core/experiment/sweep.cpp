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

#include "core/experiment/job_engine.h"
#include "core/experiment/open_loop_run.h"
#include "core/experiment/paper_protocol.h"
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
      return a == SweepAffects::Robot || a == SweepAffects::OpenLoop || a == SweepAffects::Runs;
    case RunKind::Recording:
      return a == SweepAffects::Robot || a == SweepAffects::Graph;
    case RunKind::Replay:
      return a != SweepAffects::OpenLoop && a != SweepAffects::Reflex;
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
    if (p->affects == SweepAffects::Reflex)
      throw std::invalid_argument("sweep: " + axis.name +
                                  " is a gain of the reflex baseline, which a sweep does not run "
                                  "(docs/future_work/tune_reflex.py tunes it)");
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

// The parameters of the axes a kind of run depends on, for its job's spec.
std::map<std::string, double> job_parameters(const SweepSpec& spec,
                                             const std::vector<double>& values, RunKind run) {
  std::map<std::string, double> out;
  for (std::size_t a = 0; a < spec.axes.size(); ++a)
    if (part_of(find_sweep_parameter(spec.axes[a].name)->affects, run))
      out[spec.axes[a].name] = values[a];
  return out;
}

// A key as a job id (job ids are file names).
std::string job_id(const std::string& kind, const std::string& key) {
  std::string id = file_name(kind + "__" + key);
  return id.substr(0, id.size() - 5);  // without file_name's ".json"
}

}  // namespace

SweepResults run_sweep(const SweepInputs& in, const SweepSpec& spec, const fs::path& dir,
                       JobEngine& engine, const JobProgress& progress, bool dry_run) {
  check(spec);
  const auto start = std::chrono::steady_clock::now();
  SweepResults out;
  out.spec = spec;
  const fs::path graphs_dir = fs::absolute(dir / "graphs");
  fs::create_directories(graphs_dir);
  const auto combos = combinations(spec);
  const JobSpec common = [&] {
    JobSpec j;
    j.robot = in.robot_path;
    j.motion = in.motion_path;
    j.duration = spec.duration;
    j.velocity_series = false;
    // Under noise the open-loop baseline's transitions last the paper's t_T: a sweep cell
    // has no flat replay to measure it on.
    j.transition_time = kPaperTransitionTime;
    return j;
  }();

  // Stage 1: the recordings (flat ground, or the cell's condition, seed 1) and the open-loop
  // runs, which need no graph. Stage 2: the replays, each through its cell's graph.
  JobStage first{"recordings-and-open-loop", {}}, replays{"replays", {}};
  // Runs that several cells share (an open-loop run of the same robot settings, a replay that
  // an open-loop-only parameter does not change) are one job.
  std::map<std::string, std::size_t> recording_of_key, open_loop_of_key, replay_of_key;
  for (const auto& values : combos)
    for (const std::string& condition : spec.conditions) {
      const std::string gk = graph_key(spec, values, condition);
      if (!recording_of_key.count(gk)) {
        JobSpec r = common;
        r.id = job_id("record", gk);
        r.kind = JobKind::Record;
        r.graph = (graphs_dir / file_name(gk)).string();
        r.condition =
            apply(StudySettings{}, spec, values).record_under_condition ? condition : "flat";
        r.seed = 1;
        r.transition_time.reset();
        r.parameters = job_parameters(spec, values, RunKind::Recording);
        recording_of_key[gk] = first.jobs.size();
        first.jobs.push_back(std::move(r));
      }
      for (const std::uint64_t seed : spec.seeds) {
        const std::string ok =
            run_key(settings_key(spec, values, RunKind::OpenLoop), condition, seed);
        if (!open_loop_of_key.count(ok)) {
          JobSpec o = common;
          o.id = job_id("open-loop", ok);
          o.kind = JobKind::OpenLoop;
          o.condition = condition;
          o.seed = seed;
          o.parameters = job_parameters(spec, values, RunKind::OpenLoop);
          open_loop_of_key[ok] = first.jobs.size();
          first.jobs.push_back(std::move(o));
        }
        const std::string rk =
            run_key(settings_key(spec, values, RunKind::Replay), condition, seed);
        if (replay_of_key.count(rk)) continue;
        replay_of_key[rk] = replays.jobs.size();
        JobSpec g = common;
        g.id = job_id("graph", rk);
        g.kind = JobKind::Replay;
        g.motion.clear();
        g.graph = (graphs_dir / file_name(gk)).string();
        g.condition = condition;
        g.seed = seed;
        g.transition_time.reset();
        g.parameters = job_parameters(spec, values, RunKind::Replay);
        replays.jobs.push_back(std::move(g));
      }
    }
  const StagesOutcome done =
      run_job_stages(engine, {first, replays}, JobLayout{dir / "jobs"}, progress, dry_run);
  out.runs_done = done.ran;
  out.runs_reused = done.reused;
  for (const JobFailure& f : done.failures) out.failed_jobs.push_back(f.id + ": " + f.log.string());
  out.dry_run = dry_run;
  if (dry_run) return out;

  const auto run_of = [](const std::optional<JobResult>& r) {
    return r ? sweep_run(r->run) : failed("the job left no result (see its log in jobs/logs)");
  };
  for (const auto& values : combos)
    for (const std::string& condition : spec.conditions) {
      const std::optional<JobResult>& rec =
          done.results[0][recording_of_key.at(graph_key(spec, values, condition))];
      for (const std::uint64_t seed : spec.seeds) {
        SweepCell cell{values, condition, seed, {}, {}};
        cell.open_loop = run_of(done.results[0][open_loop_of_key.at(
            run_key(settings_key(spec, values, RunKind::OpenLoop), condition, seed))]);
        // A replay of a recording that failed ran on what was recorded until then: it is
        // no replay of the cell's graph.
        if (!rec)
          cell.graph = failed("recording the graph left no result (see its log in jobs/logs)");
        else if (!rec->ok)
          cell.graph = failed("recording the graph failed: " + rec->error);
        else
          cell.graph = run_of(done.results[1][replay_of_key.at(
              run_key(settings_key(spec, values, RunKind::Replay), condition, seed))]);
        out.cells.push_back(std::move(cell));
      }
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
