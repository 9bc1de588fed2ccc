#include "core/experiment/disturbance_study.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/experiment/graph_runs.h"
#include "core/experiment/open_loop_run.h"
#include "core/experiment/parallel_runs.h"
#include "core/sim/condition.h"

namespace sg {

namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string with_base(const std::string& base, const std::string& disturbance) {
  if (base.empty() || base == "flat") return disturbance;
  std::string out = base;
  out += ",";
  out += disturbance;
  return out;
}

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double median_of(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

std::vector<DisturbanceCase> disturbance_cases(const DisturbanceStudySpec& spec) {
  std::vector<DisturbanceCase> cases;
  for (const std::string& direction : spec.push_directions)
    for (double f : spec.push_forces) {
      std::string c = "push=" + number_text(f);
      c += "@";
      c += number_text(spec.push_time);
      c += ":";
      c += direction;
      // Through the parser: the canonical spec, and a bad value is refused before any run.
      cases.push_back({"push " + direction, f,
                       Condition::parse(with_base(spec.base_condition, c)).to_string()});
    }
  for (double h : spec.obstacle_heights) {
    std::string c = "obstacle=" + number_text(h);
    c += "@";
    c += number_text(spec.obstacle_distance);
    cases.push_back(
        {"obstacle", 100 * h, Condition::parse(with_base(spec.base_condition, c)).to_string()});
  }
  return cases;
}

std::vector<DisturbanceRun> run_disturbance_study(const RobotModel& robot, const Motion& motion,
                                                  const MotionGraph& graph,
                                                  const DisturbanceStudySpec& spec, int threads,
                                                  const std::function<void(int, int)>& progress) {
  const std::vector<DisturbanceCase> cases = disturbance_cases(spec);
  std::vector<DisturbanceRun> out;
  std::vector<Job<RunResult>> jobs;
  // A push of 0 N is the same run whichever its direction: run it once, list it per family.
  std::map<std::string, std::size_t> job_of;  // condition + mode + seed -> job
  std::vector<std::size_t> run_job;
  for (const DisturbanceCase& c : cases)
    for (const char* mode_name : {"open-loop", "graph"})
      for (std::uint64_t seed : spec.seeds) {
        const std::string mode = mode_name;
        const Condition condition = Condition::parse(c.condition);
        std::string key = condition.push && condition.push->force_n == 0
                              ? "push=0@" + number_text(condition.push->start_s)
                              : c.condition;
        key += "|";
        key += mode;
        key += "|";
        key += std::to_string(seed);
        auto [it, fresh] = job_of.try_emplace(key, jobs.size());
        if (fresh) {
          const double duration = spec.duration;
          const bool all_nodes = spec.all_nodes_known;
          jobs.push_back(
              [&robot, &motion, &graph, condition, run_mode = mode, seed, duration, all_nodes]() {
                SimConfig config;
                config.seed = seed;
                RunOptions options;
                options.duration = duration;
                options.keep_velocity_series = false;
                options.noise_seed = seed;
                options.recovery_ruler = &graph;
                options.recovery_all_nodes = all_nodes;
                if (run_mode == "open-loop")
                  return run_open_loop(robot, motion, condition, config, options);
                ReplayOptions replay;
                replay.keep_trace = false;
                replay.noise_seed = seed;
                return replay_graph(robot, graph, condition, config, options, replay).run;
              });
        }
        out.push_back({c, mode, {}});
        run_job.push_back(it->second);
      }
  const std::vector<RunResult> results = run_in_parallel(jobs, threads, progress);
  for (std::size_t i = 0; i < out.size(); ++i) out[i].run = results[run_job[i]];
  return out;
}

std::vector<DisturbanceSummary> summarise(const std::vector<DisturbanceRun>& runs) {
  std::vector<DisturbanceSummary> out;
  std::size_t i = 0;
  while (i < runs.size()) {
    std::size_t j = i;
    while (j < runs.size() && runs[j].disturbance.family == runs[i].disturbance.family &&
           runs[j].disturbance.condition == runs[i].disturbance.condition &&
           runs[j].mode == runs[i].mode)
      ++j;
    DisturbanceSummary s;
    s.disturbance = runs[i].disturbance;
    s.mode = runs[i].mode;
    std::vector<double> recovery, force, torque, force_before, torque_before, progress;
    for (std::size_t k = i; k < j; ++k) {
      const RunResult& r = runs[k].run;
      const DisturbanceStats& d = r.disturbance;
      ++s.runs;
      if (!r.ok) ++s.failed;
      progress.push_back(r.forward_progress_m);
      if (d.event_time_s < 0) continue;
      ++s.events;
      if (d.recovered) {
        ++s.recovered;
        recovery.push_back(d.recovery_time_s);
      }
      if (d.tipped_over) ++s.tipped;
      force.push_back(d.peak_fsr_force_n);
      torque.push_back(d.peak_joint_torque_nm);
      force_before.push_back(d.peak_fsr_force_before_n);
      torque_before.push_back(d.peak_joint_torque_before_nm);
    }
    s.mean_recovery_s = mean_of(recovery);
    s.median_recovery_s = median_of(recovery);
    s.mean_peak_force_n = mean_of(force);
    s.mean_peak_torque_nm = mean_of(torque);
    s.mean_peak_force_before_n = mean_of(force_before);
    s.mean_peak_torque_before_nm = mean_of(torque_before);
    s.mean_progress_m = mean_of(progress);
    out.push_back(s);
    i = j;
  }
  return out;
}

std::string disturbance_runs_csv(const std::vector<DisturbanceRun>& runs) {
  std::string out =
      "family,x,condition,mode,seed,ok,event_time_s,recovered,recovery_time_s,max_distance,"
      "known_fraction_before,"
      "tipped_over,tip_time_s,fall_time_s,peak_fsr_force_n,peak_joint_torque_nm,"
      "peak_fsr_force_before_n,peak_joint_torque_before_nm,forward_progress_m\n";
  char line[512];
  for (const DisturbanceRun& r : runs) {
    const DisturbanceStats& d = r.run.disturbance;
    std::snprintf(line, sizeof line,
                  "%s,%g,\"%s\",%s,%llu,%d,%.3f,%d,%.3f,%.3f,%.3f,%d,%.3f,%.3f,%.2f,%.3f,%.2f,%.3f,"
                  "%.4f\n",
                  r.disturbance.family.c_str(), r.disturbance.x, r.disturbance.condition.c_str(),
                  r.mode.c_str(), static_cast<unsigned long long>(r.run.seed), r.run.ok ? 1 : 0,
                  d.event_time_s, d.recovered ? 1 : 0, d.recovery_time_s, d.max_distance,
                  d.known_fraction_before, d.tipped_over ? 1 : 0, d.tip_time_s, r.run.fall_time_s,
                  d.peak_fsr_force_n, d.peak_joint_torque_nm, d.peak_fsr_force_before_n,
                  d.peak_joint_torque_before_nm, r.run.forward_progress_m);
    out += line;
  }
  return out;
}

std::string disturbance_summary_csv(const std::vector<DisturbanceSummary>& summary) {
  std::string out =
      "family,x,condition,mode,runs,failed,events,recovered,tipped,mean_recovery_s,"
      "median_recovery_s,mean_peak_fsr_force_n,mean_peak_joint_torque_nm,"
      "mean_peak_fsr_force_before_n,mean_peak_joint_torque_before_nm,mean_progress_m\n";
  char line[512];
  for (const DisturbanceSummary& s : summary) {
    std::snprintf(
        line, sizeof line, "%s,%g,\"%s\",%s,%d,%d,%d,%d,%d,%.3f,%.3f,%.2f,%.3f,%.2f,%.3f,%.4f\n",
        s.disturbance.family.c_str(), s.disturbance.x, s.disturbance.condition.c_str(),
        s.mode.c_str(), s.runs, s.failed, s.events, s.recovered, s.tipped, s.mean_recovery_s,
        s.median_recovery_s, s.mean_peak_force_n, s.mean_peak_torque_nm, s.mean_peak_force_before_n,
        s.mean_peak_torque_before_nm, s.mean_progress_m);
    out += line;
  }
  return out;
}

std::string disturbance_summary_markdown(const std::vector<DisturbanceSummary>& summary) {
  std::string out =
      "| disturbance | mode | reached | recovered | median recovery (s) | tipped | peak FSR "
      "force after / before (N) | peak servo torque after / before (N m) | progress (m) |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  char line[512];
  for (const DisturbanceSummary& s : summary) {
    std::snprintf(line, sizeof line,
                  "| %s | %s | %d/%d | %d/%d | %.2f | %d/%d | %.1f / %.1f | %.2f / %.2f | %.2f |\n",
                  s.disturbance.condition.c_str(), s.mode.c_str(), s.events, s.runs, s.recovered,
                  s.events, s.median_recovery_s, s.tipped, s.events, s.mean_peak_force_n,
                  s.mean_peak_force_before_n, s.mean_peak_torque_nm, s.mean_peak_torque_before_nm,
                  s.mean_progress_m);
    out += line;
  }
  return out;
}

}  // namespace sg
