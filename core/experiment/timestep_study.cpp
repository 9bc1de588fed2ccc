#include "core/experiment/timestep_study.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <sstream>
#include <tuple>
#include <utility>

#include "core/experiment/graph_runs.h"
#include "core/experiment/open_loop_run.h"
#include "core/experiment/parallel_runs.h"
#include "core/graph/graph_pruning.h"

namespace sg {

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

SimConfig config_of(const SolverSetting& s, std::uint64_t seed) {
  SimConfig c;
  c.dt = s.dt;
  c.iterations = s.iterations;
  c.over_relaxation = s.over_relaxation;
  c.seed = seed;
  return c;
}

// One job's output: an open-loop run, a recording or the kneeling checks of one setting.
struct JobOutput {
  RunResult run;
  double cpu_s = 0, simulated_s = 0;
  bool recorded = false;
  std::string record_note;
  int nodes = 0, edges = 0, pruned_nodes = 0, pruned_edges = 0;
  KneelingChecks checks;
};

int record_count(const TimestepStudyOptions& o) {
  return std::clamp(o.record_seeds, 0, static_cast<int>(o.seeds.size()));
}

// Mean and standard error of the mean.
std::pair<double, double> mean_and_se(const std::vector<double>& x) {
  if (x.empty()) return {0, 0};
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  if (x.size() < 2) return {mean, 0};
  double ss = 0;
  for (double v : x) ss += (v - mean) * (v - mean);
  return {mean, std::sqrt(ss / static_cast<double>(x.size() - 1) / static_cast<double>(x.size()))};
}

// A difference of means that exceeds both the relative tolerance and twice its standard error.
bool departs(double value, double value_se, double reference, double reference_se,
             double tolerance) {
  const double d = std::abs(value - reference);
  return !(d <= tolerance * std::abs(reference)) &&
         !(d <= 2 * std::sqrt(value_se * value_se + reference_se * reference_se));
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

double relative(double value, double reference) {
  return reference == 0 ? (value == 0 ? 0 : INFINITY) : value / reference - 1;
}

}  // namespace

std::string SolverSetting::label() const {
  std::ostringstream s;
  s << "dt " << dt * 1e3 << " ms, " << iterations << " it, w " << over_relaxation;
  return s.str();
}

TimestepStudy run_timestep_study(const RobotModel& robot, const Motion& motion,
                                 const TimestepStudyOptions& options,
                                 const std::function<void(int, int)>& progress) {
  std::vector<Job<JobOutput>> jobs;
  for (const SolverSetting& s : options.settings) {
    for (const std::string& condition : options.conditions) {
      for (const std::uint64_t seed : options.seeds) {
        jobs.push_back([&robot, &motion, &options, s, condition, seed] {
          JobOutput out;
          RunOptions o;
          o.duration = options.duration;
          o.keep_velocity_series = false;
          const double cpu0 = thread_cpu_seconds();
          out.run =
              run_open_loop(robot, motion, Condition::parse(condition), config_of(s, seed), o);
          out.cpu_s = thread_cpu_seconds() - cpu0;
          out.simulated_s = out.run.duration_s + o.settle_time;
          return out;
        });
      }
    }
    for (int k = 0; k < record_count(options); ++k) {
      const std::uint64_t seed = options.seeds[static_cast<size_t>(k)];
      jobs.push_back([&robot, &motion, &options, s, seed] {
        JobOutput out;
        RecordOptions o;
        o.executions = options.record_executions;
        // The sensors are sampled every 2 ms (interpretation (7)): a step that does not divide
        // that cannot record the paper's graph.
        const long n = std::lround(o.sample_period / s.dt);
        if (n < 1 || std::abs(static_cast<double>(n) * s.dt - o.sample_period) > 1e-9) {
          out.record_note = "the 2 ms sensor sample period is not a whole number of steps";
          return out;
        }
        const RecordResult r = record_graph(robot, motion, Condition{}, config_of(s, seed), o);
        if (!r.ok) {
          out.record_note = r.error;
          return out;
        }
        out.recorded = true;
        out.nodes = static_cast<int>(r.graph->node_count());
        out.edges = static_cast<int>(r.graph->edge_count());
        const MotionGraph pruned = prune(*r.graph);
        out.pruned_nodes = static_cast<int>(pruned.node_count());
        out.pruned_edges = static_cast<int>(pruned.edge_count());
        return out;
      });
    }
    jobs.push_back([&robot, &motion, s] {
      JobOutput out;
      out.checks = measure_kneeling_checks(robot, motion, config_of(s, 1));
      return out;
    });
  }
  const std::vector<JobOutput> outputs = run_in_parallel(jobs, options.threads, progress);

  TimestepStudy study;
  study.options = options;
  size_t next = 0;
  for (const SolverSetting& s : options.settings) {
    SettingResult row;
    row.setting = s;
    double cpu = 0, simulated = 0;
    for (const std::string& condition : options.conditions) {
      StudyConditionRuns c;
      c.condition = condition;
      c.velocity_min = INFINITY;
      c.velocity_max = -INFINITY;
      std::vector<double> v, roll;
      for (size_t k = 0; k < options.seeds.size(); ++k) {
        const JobOutput& o = outputs[next++];
        cpu += o.cpu_s;
        simulated += o.simulated_s;
        if (!o.run.ok) ++c.failed;
        v.push_back(o.run.mean_velocity_cm_s);
        roll.push_back(o.run.roll_variance_rad2);
        c.velocity_min = std::min(c.velocity_min, v.back());
        c.velocity_max = std::max(c.velocity_max, v.back());
        c.progress_mean += o.run.forward_progress_m;
      }
      std::tie(c.velocity_mean, c.velocity_se) = mean_and_se(v);
      std::tie(c.roll_variance_mean, c.roll_variance_se) = mean_and_se(roll);
      c.progress_mean /= static_cast<double>(std::max<size_t>(1, options.seeds.size()));
      row.conditions.push_back(c);
    }
    row.graph_recorded = true;
    const double recordings = std::max(1, record_count(options));
    row.graph_recorded = record_count(options) > 0;
    if (!row.graph_recorded) row.graph_note = "not recorded";
    for (int k = 0; k < record_count(options); ++k) {
      const JobOutput& rec = outputs[next++];
      if (!rec.recorded) {
        row.graph_recorded = false;
        row.graph_note = rec.record_note;
      }
      row.graph_nodes += rec.nodes / recordings;
      row.graph_edges += rec.edges / recordings;
      row.pruned_nodes += rec.pruned_nodes / recordings;
      row.pruned_edges += rec.pruned_edges / recordings;
    }
    row.checks = outputs[next++].checks;
    row.real_time_factor = cpu > 0 ? simulated / cpu : 0;
    study.results.push_back(row);
  }
  return study;
}

std::vector<std::string> study_deviations(const SettingResult& row, const SettingResult& reference,
                                          const StudyTolerance& tolerance) {
  std::vector<std::string> out;
  for (size_t i = 0; i < row.conditions.size() && i < reference.conditions.size(); ++i) {
    const StudyConditionRuns& c = row.conditions[i];
    const StudyConditionRuns& r = reference.conditions[i];
    if (c.failed > 0) out.push_back(c.condition + ": " + std::to_string(c.failed) + " runs failed");
    if (departs(c.velocity_mean, c.velocity_se, r.velocity_mean, r.velocity_se, tolerance.velocity))
      out.push_back(c.condition + ": v " +
                    fixed(100 * relative(c.velocity_mean, r.velocity_mean), 1) + " %");
    if (departs(c.roll_variance_mean, c.roll_variance_se, r.roll_variance_mean, r.roll_variance_se,
                tolerance.roll_variance))
      out.push_back(c.condition + ": roll variance " +
                    fixed(100 * relative(c.roll_variance_mean, r.roll_variance_mean), 1) + " %");
  }
  if (!row.graph_recorded) {
    out.push_back("no graph: " + row.graph_note);
  } else if (reference.graph_recorded) {
    const double dn = relative(row.pruned_nodes, reference.pruned_nodes);
    if (!(std::abs(dn) <= tolerance.graph_nodes))
      out.push_back("pruned graph nodes " + fixed(100 * dn, 1) + " %");
  }
  for (const std::string& f : row.checks.failures()) out.push_back("kneeling: " + f);
  return out;
}

int cheapest_within_tolerance(const TimestepStudy& study, const StudyTolerance& tolerance) {
  int best = -1;
  for (size_t i = 1; i < study.results.size(); ++i) {
    const SettingResult& r = study.results[i];
    if (!study_deviations(r, study.results[0], tolerance).empty()) continue;
    if (best < 0) {
      best = static_cast<int>(i);
      continue;
    }
    const SolverSetting& b = study.results[static_cast<size_t>(best)].setting;
    if (r.setting.sweeps_per_ms() < b.sweeps_per_ms() ||
        (r.setting.sweeps_per_ms() == b.sweeps_per_ms() && r.setting.dt > b.dt))
      best = static_cast<int>(i);
  }
  return best;
}

std::string timestep_study_markdown(const TimestepStudy& study, const StudyTolerance& tolerance) {
  std::ostringstream md;
  const TimestepStudyOptions& o = study.options;
  md << "Open-loop crawl, " << o.duration << " s per run, " << o.seeds.size() << " seeds ("
     << (o.seeds.empty() ? 0 : o.seeds.front()) << "–" << (o.seeds.empty() ? 0 : o.seeds.back())
     << "), mean ± standard error (min–max); graph recorded on flat ground over "
     << o.record_executions << " periods on the first " << record_count(o)
     << " seeds (means); kneeling checks of tests/core/test_physics.cpp. Each value's "
        "change "
        "from the first row (the finest setting) in brackets. Tolerance: v within "
     << fixed(100 * tolerance.velocity, 0) << " %, roll variance within "
     << fixed(100 * tolerance.roll_variance, 0) << " %, pruned graph nodes within "
     << fixed(100 * tolerance.graph_nodes, 0)
     << " %, or a difference of means within twice its standard error; every kneeling "
        "check passed. RTF: simulated s per CPU s of the open-loop runs "
        "(one core, as the machine's load let it).\n\n";
  md << "| setting | sweeps/ms | RTF |";
  for (const std::string& c : o.conditions) md << " v " << c << " cm/s | roll var " << c << " |";
  md << " graph nodes/edges (pruned) | kneeling | within tolerance |\n|---|---|---|";
  for (size_t i = 0; i < o.conditions.size(); ++i) md << "---|---|";
  md << "---|---|---|\n";
  const SettingResult* reference = study.results.empty() ? nullptr : &study.results[0];
  const int best = cheapest_within_tolerance(study, tolerance);
  for (size_t i = 0; i < study.results.size(); ++i) {
    const SettingResult& r = study.results[i];
    md << "| "
       << (static_cast<int>(i) == best ? "**" + r.setting.label() + "**" : r.setting.label())
       << " | " << fixed(r.setting.sweeps_per_ms(), 1) << " | " << fixed(r.real_time_factor, 1)
       << " |";
    for (size_t k = 0; k < r.conditions.size(); ++k) {
      const StudyConditionRuns& c = r.conditions[k];
      const StudyConditionRuns& ref = reference->conditions[k];
      md << " " << fixed(c.velocity_mean, 2) << " ± " << fixed(c.velocity_se, 2) << " ("
         << fixed(c.velocity_min, 2) << "–" << fixed(c.velocity_max, 2) << ")";
      if (i > 0)
        md << " [" << fixed(100 * relative(c.velocity_mean, ref.velocity_mean), 1) << " %]";
      if (c.failed) md << " " << c.failed << " failed";
      md << " | " << fixed(1e4 * c.roll_variance_mean, 2) << " ± "
         << fixed(1e4 * c.roll_variance_se, 2) << "e-4";
      if (i > 0)
        md << " [" << fixed(100 * relative(c.roll_variance_mean, ref.roll_variance_mean), 0)
           << " %]";
      md << " |";
    }
    if (r.graph_recorded) {
      md << " " << fixed(r.graph_nodes, 0) << "/" << fixed(r.graph_edges, 0) << " ("
         << fixed(r.pruned_nodes, 0) << "/" << fixed(r.pruned_edges, 0) << ")";
      if (i > 0 && reference->graph_recorded)
        md << " [" << fixed(100 * relative(r.pruned_nodes, reference->pruned_nodes), 0) << " %]";
    } else {
      md << " n/a: " << r.graph_note;
    }
    const std::vector<std::string> failures = r.checks.failures();
    md << " | " << (failures.empty() ? "pass" : std::to_string(failures.size()) + " fail") << " | ";
    if (i == 0) {
      md << "reference";
    } else {
      const std::vector<std::string> d = study_deviations(r, *reference, tolerance);
      if (d.empty()) md << "yes";
      for (size_t k = 0; k < d.size(); ++k) md << (k ? "; " : "no: ") << d[k];
    }
    md << " |\n";
  }
  if (best >= 0)
    md << "\nCheapest within tolerance: **"
       << study.results[static_cast<size_t>(best)].setting.label() << "**.\n";
  else
    md << "\nNo setting is within tolerance.\n";
  return md.str();
}

std::string timestep_study_json(const TimestepStudy& study, const StudyTolerance& tolerance) {
  nlohmann::json j;
  const TimestepStudyOptions& o = study.options;
  j["duration_s"] = o.duration;
  j["seeds"] = o.seeds;
  j["conditions"] = o.conditions;
  j["record_executions"] = o.record_executions;
  j["tolerance"] = {{"velocity", tolerance.velocity},
                    {"roll_variance", tolerance.roll_variance},
                    {"graph_nodes", tolerance.graph_nodes}};
  const int best = cheapest_within_tolerance(study, tolerance);
  for (size_t i = 0; i < study.results.size(); ++i) {
    const SettingResult& r = study.results[i];
    nlohmann::json row;
    row["dt_s"] = r.setting.dt;
    row["iterations"] = r.setting.iterations;
    row["over_relaxation"] = r.setting.over_relaxation;
    row["real_time_factor"] = r.real_time_factor;
    for (const StudyConditionRuns& c : r.conditions)
      row["conditions"][c.condition] = {{"velocity_mean_cm_s", c.velocity_mean},
                                        {"velocity_se_cm_s", c.velocity_se},
                                        {"roll_variance_se_rad2", c.roll_variance_se},
                                        {"velocity_min_cm_s", c.velocity_min},
                                        {"velocity_max_cm_s", c.velocity_max},
                                        {"roll_variance_mean_rad2", c.roll_variance_mean},
                                        {"forward_progress_mean_m", c.progress_mean},
                                        {"failed_runs", c.failed}};
    row["graph"] = {{"recorded", r.graph_recorded},   {"note", r.graph_note},
                    {"nodes", r.graph_nodes},         {"edges", r.graph_edges},
                    {"pruned_nodes", r.pruned_nodes}, {"pruned_edges", r.pruned_edges}};
    const KneelingChecks& k = r.checks;
    row["kneeling"] = {{"creep_m", k.creep_m},
                       {"hold_error_rad", k.hold_error_rad},
                       {"weight_fraction", k.weight_fraction},
                       {"hands_fraction", k.hands_fraction},
                       {"shins_fraction", k.shins_fraction},
                       {"trunk_force_n", k.trunk_force_n},
                       {"half_mass_force_ratio", k.half_mass_force_ratio},
                       {"slide_reference_m", k.slide_reference_m},
                       {"slide_slippery_m", k.slide_slippery_m},
                       {"neck_after_50ms_rad", k.neck_after_50ms_rad},
                       {"neck_speed_bound_rad", k.neck_speed_bound_rad},
                       {"neck_after_1s_rad", k.neck_after_1s_rad},
                       {"slope_roll_error", k.slope_roll_error},
                       {"error", k.error},
                       {"failures", k.failures()}};
    row["deviations"] =
        i == 0 ? std::vector<std::string>{} : study_deviations(r, study.results[0], tolerance);
    row["chosen"] = static_cast<int>(i) == best;
    j["settings"].push_back(row);
  }
  return j.dump(1) + "\n";
}

}  // namespace sg
