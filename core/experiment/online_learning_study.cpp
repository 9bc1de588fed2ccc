#include "core/experiment/online_learning_study.h"

#include <cmath>
#include <numeric>
#include <sstream>

#include "core/experiment/learning_progress.h"
#include "core/experiment/parallel_runs.h"
#include "core/graph/online_learning.h"
#include "core/sim/condition.h"

namespace sg {

LearningReplay learning_replay(const RobotModel& robot, const MotionGraph& graph,
                               const Condition& condition, const SimConfig& config,
                               RunOptions run_options, ReplayOptions options, LearnRule rule) {
  options.keep_trace = true;
  options.player.trace_commands = true;
  if (rule == LearnRule::Progress) run_options.keep_trajectory = true;
  ReplayResult r = replay_graph(robot, graph, condition, config, run_options, options);
  const bool learn = r.run.ok && r.trace;
  MotionGraph learned = graph;
  if (learn && rule == LearnRule::Count) learned = learn_from_trace(graph, *r.trace);
  if (learn && rule == LearnRule::Progress) {
    const double period = graph.metadata().period;
    TraceProgress progress{r.trace_transitions, {}};
    progress.progress_m = progress_around(r.run, r.trace_transitions,
                                          period > 0.0 ? period : kProgressWindowAperiodic);
    learned = learn_from_trace(graph, *r.trace, progress);
  }
  // The trajectory was kept for the reward only.
  r.run.com_trajectory.clear();
  r.run.torso_roll_rad.clear();
  r.run.torso_heading_rad.clear();
  LearningReplay out{std::move(r), std::move(learned), 0, 0};
  out.nodes_added = static_cast<long>(out.learned.node_count() - graph.node_count());
  out.edges_added = static_cast<long>(out.learned.edge_count() - graph.edge_count());
  return out;
}

namespace {

LearnEpisode learn_episode_of(const RunResult& run, const MotionGraph& played) {
  LearnEpisode e;
  e.velocity_cm_s = run.mean_velocity_cm_s;
  e.progress_m = run.forward_progress_m;
  e.ok = run.ok;
  e.nodes = static_cast<long>(played.node_count());
  e.edges = static_cast<long>(played.edge_count());
  std::int64_t total = 0;
  for (const std::int64_t n : run.graph.decisions_per_branch) total += n;
  e.edge_share = total > 0 ? static_cast<double>(run.graph.decisions_per_branch[0]) /
                                 static_cast<double>(total)
                           : 0.0;
  return e;
}

struct LearnStudyJob {
  LearnChain chain;
  LearnEpisode base;
  bool is_chain = true;
};

RunOptions learn_run_options(const LearnStudyOptions& o, std::uint64_t seed) {
  RunOptions r;
  r.duration = o.duration;
  r.keep_velocity_series = false;
  r.noise_seed = seed;
  return r;
}

ReplayOptions learn_replay_options(const LearnStudyOptions& o, std::uint64_t seed) {
  ReplayOptions r;
  r.noise_seed = seed;
  r.player.online_share_cap = o.online_share_cap;
  return r;
}

double learn_mean(const std::vector<double>& v) {
  return v.empty() ? NAN : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double learn_standard_error(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = learn_mean(v);
  double ss = 0;
  for (const double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
}

std::string learn_fixed(double x, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << x;
  return s.str();
}

}  // namespace

LearnStudy run_learn_study(const RobotModel& robot, const MotionGraph& offline,
                           const LearnStudyOptions& options,
                           const std::function<void(int, int)>& progress) {
  const Condition check = Condition::parse(options.check_condition, "check condition");
  std::vector<Condition> conditions;
  for (const std::string& c : options.conditions) conditions.push_back(Condition::parse(c));
  std::vector<Job<LearnStudyJob>> jobs;
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    for (const std::uint64_t seed : options.seeds) {
      jobs.push_back([&, c, seed] {
        LearnStudyJob job;
        job.chain.condition = options.conditions[c];
        job.chain.seed = seed;
        SimConfig config;
        config.seed = seed;
        const RunOptions run = learn_run_options(options, seed);
        const ReplayOptions replay = learn_replay_options(options, seed);
        MotionGraph graph = offline;
        for (int k = 0; k < options.episodes; ++k) {
          LearningReplay l =
              learning_replay(robot, graph, conditions[c], config, run, replay, options.rule);
          LearnEpisode e = learn_episode_of(l.replay.run, graph);
          e.nodes_added = l.nodes_added;
          e.edges_added = l.edges_added;
          if (!e.ok && job.chain.error.empty()) job.chain.error = l.replay.run.error;
          job.chain.episodes.push_back(e);
          graph = std::move(l.learned);
        }
        const ReplayResult r = replay_graph(robot, graph, check, config, run, replay);
        job.chain.check = learn_episode_of(r.run, graph);
        if (options.on_chain) options.on_chain(job.chain);
        return job;
      });
    }
  }
  for (const std::uint64_t seed : options.seeds) {
    jobs.push_back([&, seed] {
      LearnStudyJob job;
      job.is_chain = false;
      SimConfig config;
      config.seed = seed;
      const ReplayResult r =
          replay_graph(robot, offline, check, config, learn_run_options(options, seed),
                       learn_replay_options(options, seed));
      job.base = learn_episode_of(r.run, offline);
      return job;
    });
  }
  LearnStudy study;
  study.options = options;
  for (LearnStudyJob& j : run_in_parallel(jobs, options.threads, progress)) {
    if (j.is_chain)
      study.chains.push_back(std::move(j.chain));
    else
      study.check_base.push_back(j.base);
  }
  return study;
}

std::string learn_study_markdown(const LearnStudy& study) {
  const LearnStudyOptions& o = study.options;
  std::ostringstream md;
  md << "Mean velocity v (cm/s) per episode, mean over seeds";
  for (const std::uint64_t s : o.seeds) md << " " << s;
  md << " (+- standard error); " << o.duration << " s episodes, learning rule "
     << learn_rule_name(o.rule) << ", online share cap "
     << (std::isinf(o.online_share_cap) ? std::string("none") : learn_fixed(o.online_share_cap, 2))
     << ". Progress: forward progress (m) of the episode.\n\n";
  md << "| condition | episode | v (cm/s) | progress (m) | nodes played | nodes added | edge "
        "decisions |\n|---|---|---|---|---|---|---|\n";
  for (const std::string& c : o.conditions) {
    for (int k = 0; k < o.episodes; ++k) {
      std::vector<double> v, p, n, a, share;
      for (const LearnChain& chain : study.chains) {
        if (chain.condition != c) continue;
        const LearnEpisode& e = chain.episodes[static_cast<std::size_t>(k)];
        v.push_back(e.velocity_cm_s);
        p.push_back(e.progress_m);
        n.push_back(static_cast<double>(e.nodes));
        a.push_back(static_cast<double>(e.nodes_added));
        share.push_back(100 * e.edge_share);
      }
      md << "| " << c << " | " << k + 1 << " | " << learn_fixed(learn_mean(v), 2) << " +- "
         << learn_fixed(learn_standard_error(v), 2) << " | " << learn_fixed(learn_mean(p), 2)
         << " | " << learn_fixed(learn_mean(n), 0) << " | " << learn_fixed(learn_mean(a), 1)
         << " | " << learn_fixed(learn_mean(share), 0) << " % |\n";
    }
  }
  md << "\nForgetting check: each graph replayed on " << o.check_condition << " (" << o.duration
     << " s, the same seeds).\n\n| graph | v (cm/s) | progress (m) | nodes |\n|---|---|---|---|\n";
  std::vector<double> bv, bp;
  for (const LearnEpisode& e : study.check_base)
    bv.push_back(e.velocity_cm_s), bp.push_back(e.progress_m);
  md << "| offline (not learnt) | " << learn_fixed(learn_mean(bv), 2) << " +- "
     << learn_fixed(learn_standard_error(bv), 2) << " | " << learn_fixed(learn_mean(bp), 2) << " | "
     << (study.check_base.empty() ? 0 : study.check_base.front().nodes) << " |\n";
  for (const std::string& c : o.conditions) {
    std::vector<double> v, p, n;
    for (const LearnChain& chain : study.chains) {
      if (chain.condition != c) continue;
      v.push_back(chain.check.velocity_cm_s);
      p.push_back(chain.check.progress_m);
      n.push_back(static_cast<double>(chain.check.nodes));
    }
    md << "| learnt on " << c << " | " << learn_fixed(learn_mean(v), 2) << " +- "
       << learn_fixed(learn_standard_error(v), 2) << " | " << learn_fixed(learn_mean(p), 2) << " | "
       << learn_fixed(learn_mean(n), 0) << " |\n";
  }
  for (const LearnChain& chain : study.chains)
    if (!chain.error.empty())
      md << "\n"
         << chain.condition << " seed " << chain.seed << " blew up: " << chain.error << "\n";
  return md.str();
}

std::string learn_study_csv(const LearnStudy& study) {
  std::ostringstream csv;
  csv << "condition,seed,episode,velocity_cm_s,progress_m,ok,nodes,edges,nodes_added,"
         "edges_added,edge_share\n";
  const auto row = [&](const std::string& c, std::uint64_t seed, const std::string& episode,
                       const LearnEpisode& e) {
    csv << c << "," << seed << "," << episode << "," << e.velocity_cm_s << "," << e.progress_m
        << "," << (e.ok ? 1 : 0) << "," << e.nodes << "," << e.edges << "," << e.nodes_added << ","
        << e.edges_added << "," << e.edge_share << "\n";
  };
  for (const LearnChain& chain : study.chains) {
    for (std::size_t k = 0; k < chain.episodes.size(); ++k)
      row("\"" + chain.condition + "\"", chain.seed, std::to_string(k + 1), chain.episodes[k]);
    row("\"" + chain.condition + "\"", chain.seed, "check:" + study.options.check_condition,
        chain.check);
  }
  for (std::size_t s = 0; s < study.check_base.size(); ++s)
    row("offline", study.options.seeds[s], "check:" + study.options.check_condition,
        study.check_base[s]);
  return csv.str();
}

}  // namespace sg
