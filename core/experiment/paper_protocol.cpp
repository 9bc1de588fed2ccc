#include "core/experiment/paper_protocol.h"

#include <chrono>
#include <cmath>

#include "core/experiment/parallel_runs.h"
#include "core/graph/graph_pruning.h"

namespace sg {

const std::vector<PaperReference>& paper_references() {
  static const std::vector<PaperReference> refs = {
      {"flat", "identical conditions", 5.25, 7.86}, {"friction=0.1", "friction 10 %", 4.84, 8.12},
      {"mass=0.5", "half weight", 4.62, 7.22},      {"slope=20", "20 deg slope", 2.81, 5.79},
      {"rough", "rough terrain", 0.54, 1.37},
  };
  return refs;
}

namespace {

using Progress = std::function<void(const std::string&, int, int)>;

// 1. The graph: open-loop executions on flat ground (Sec. III).
void record_stage(const RobotModel& robot, const Motion& motion, const PaperProtocol& protocol,
                  const Progress& progress, PaperResults& out) {
  RecordOptions record;
  record.executions = protocol.record_executions;
  record.Delta = protocol.Delta;
  record.progress = [&](double f) {
    if (progress) progress("record", static_cast<int>(100 * f), 100);
  };
  RecordResult rec = record_graph(robot, motion, Condition{}, SimConfig{}, record);
  out.record_ok = rec.ok;
  out.record_error = rec.error;
  out.record_wall_s = rec.wall_time_s;
  out.graph = std::move(rec.graph);
  out.graph_nodes = out.graph->node_count();
  out.graph_edges = out.graph->edge_count();
  out.pruned = std::make_unique<MotionGraph>(prune(*out.graph));
}

// 2. Open-loop vs graph replay in each condition, seeds protocol.seed(0..S-1) (Sec. III-A,
// III-B); the trace of the first seed's replay is kept for Fig. 4.
void conditions_stage(const RobotModel& robot, const Motion& motion, const PaperProtocol& protocol,
                      int threads, const Progress& progress, PaperResults& out) {
  const MotionGraph& pruned = *out.pruned;
  RunOptions run;
  run.duration = protocol.duration;
  struct Replay {
    RunResult run;
    std::shared_ptr<MotionGraph> trace;
  };
  std::vector<Job<Replay>> jobs;
  for (const PaperReference& ref : paper_references()) {
    const Condition c = Condition::parse(ref.condition);
    for (int s = 0; s < protocol.seeds; ++s) {
      SimConfig config;
      config.seed = protocol.seed(s);
      jobs.push_back([&, c, config] {
        return Replay{run_open_loop(robot, motion, c, config, run), nullptr};
      });
      jobs.push_back([&, c, config, s] {
        ReplayOptions o;
        o.keep_trace = s == 0;
        ReplayResult r = replay_graph(robot, pruned, c, config, run, o);
        return Replay{std::move(r.run), std::shared_ptr<MotionGraph>(std::move(r.trace))};
      });
    }
  }
  const std::vector<Replay> done = run_in_parallel<Replay>(jobs, threads, [&](int d, int n) {
    if (progress) progress("conditions", d, n);
  });
  size_t k = 0;
  for (const PaperReference& ref : paper_references()) {
    ConditionRuns cr{ref.condition, ref.label, {}, {}, {}};
    for (int s = 0; s < protocol.seeds; ++s) {
      cr.open_loop.push_back(done[k++].run);
      const Replay& g = done[k++];
      cr.graph.push_back(g.run);
      if (s == 0 && g.trace) out.traces.push_back(std::make_unique<MotionGraph>(*g.trace));
    }
    out.conditions.push_back(std::move(cr));
  }
}

// 3. t_T: the mean state-transition time of the graph replays in identical conditions. When
// none completed a transition (every replay blew up), the paper's 45 ms stands in, and the
// results say so.
void transition_time_stage(PaperResults& out) {
  double sum = 0;
  int n = 0;
  for (const RunResult& r : out.conditions[0].graph)
    if (r.ok && r.graph.mean_transition_time_s > 0) sum += r.graph.mean_transition_time_s, ++n;
  out.transition_time_measured = n > 0;
  out.transition_time_s = n ? sum / n : kPaperTransitionTime;
}

// 4. The graph's tempo in identical conditions, and open-loop at that tempo in every condition
// and seed (the baseline that separates tempo from correction).
void tempo_stage(const RobotModel& robot, const Motion& motion, const PaperProtocol& protocol,
                 int threads, const Progress& progress, PaperResults& out) {
  double sum = 0;
  int n = 0;
  for (const RunResult& r : out.conditions[0].graph)
    if (r.ok && r.tempo > 0) sum += r.tempo, ++n;
  out.graph_tempo_measured = n > 0;
  out.graph_tempo = n ? sum / n : 1.0;
  RunOptions run;
  run.duration = protocol.duration;
  run.tempo = out.graph_tempo;
  std::vector<Job<RunResult>> jobs;
  for (const ConditionRuns& cr : out.conditions) {
    const Condition c = Condition::parse(cr.condition);
    for (int s = 0; s < protocol.seeds; ++s) {
      SimConfig config;
      config.seed = protocol.seed(s);
      jobs.push_back([&, c, config] { return run_open_loop(robot, motion, c, config, run); });
    }
  }
  const std::vector<RunResult> done = run_in_parallel<RunResult>(jobs, threads, [&](int d, int m) {
    if (progress) progress("tempo", d, m);
  });
  std::size_t k = 0;
  for (ConditionRuns& cr : out.conditions)
    for (int s = 0; s < protocol.seeds; ++s) cr.open_loop_at_graph_tempo.push_back(done[k++]);
}

// 5. Servo noise on rough terrain, noise_runs each way (Sec. III-C); each run its own tiles.
void noise_stage(const RobotModel& robot, const Motion& motion, const PaperProtocol& protocol,
                 int threads, const Progress& progress, PaperResults& out) {
  const MotionGraph& pruned = *out.pruned;
  const Condition noisy = Condition::parse("rough,noise");
  RunOptions run;
  run.duration = protocol.duration;
  std::vector<Job<RunResult>> jobs;
  RunOptions noisy_run = run;
  noisy_run.transition_time = out.transition_time_s;
  for (int s = 1; s <= protocol.noise_runs; ++s) {
    SimConfig config;
    config.seed = 1000 + static_cast<std::uint64_t>(s);
    RunOptions o = noisy_run;
    o.noise_seed = config.seed;
    jobs.push_back([&, config, o] { return run_open_loop(robot, motion, noisy, config, o); });
    jobs.push_back([&, config] {
      ReplayOptions r;
      r.keep_trace = false;
      r.noise_seed = config.seed;
      return replay_graph(robot, pruned, noisy, config, run, r).run;
    });
  }
  const std::vector<RunResult> done = run_in_parallel<RunResult>(jobs, threads, [&](int d, int m) {
    if (progress) progress("noise", d, m);
  });
  out.noise = {noisy.to_string(), "rough terrain + servo noise", {}, {}, {}};
  for (size_t i = 0; i < done.size(); i += 2) {
    out.noise.open_loop.push_back(done[i]);
    out.noise.graph.push_back(done[i + 1]);
  }
}

}  // namespace

PaperResults run_paper_protocol(const RobotModel& robot, const Motion& motion,
                                const PaperProtocol& protocol, int threads,
                                const Progress& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  PaperResults out;
  out.protocol = protocol;
  out.threads = threads;
  record_stage(robot, motion, protocol, progress, out);
  if (!out.record_ok) return out;
  const auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  const auto conditions_start = std::chrono::steady_clock::now();
  conditions_stage(robot, motion, protocol, threads, progress, out);
  out.conditions_wall_s = seconds_since(conditions_start);
  transition_time_stage(out);
  const auto tempo_start = std::chrono::steady_clock::now();
  tempo_stage(robot, motion, protocol, threads, progress, out);
  out.tempo_wall_s = seconds_since(tempo_start);
  const auto noise_start = std::chrono::steady_clock::now();
  noise_stage(robot, motion, protocol, threads, progress, out);
  out.noise_wall_s = seconds_since(noise_start);
  out.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace sg
