// Soak: one long graph replay (default 1 hour of simulated time) under rough terrain with
// servo noise, the hardest condition of the paper, watching memory and speed as it goes.
//
//   soak_replay [--duration S] [--every S] [--graph G] [--trace] [--series] [--json OUT]
//
// Every `--every` simulated seconds it prints the simulated time, the steps per second of CPU
// time in that interval (CPU time, not wall time: the machines are shared), the resident set
// and the bytes the heap holds. At the end: peak resident set, speed in the first and the last
// interval, and the heap's growth after the first interval. The exit code is 1 when the heap
// grew by more than --max-growth-kib after the first interval, 0 otherwise; speed is reported,
// never judged (a timed assertion would fail on a busy machine).
//
// By default the replay keeps neither the Fig. 4 trace nor the v(t) series, which grow with
// the run by design; --trace and --series turn them on to measure what they cost.
#include <malloc.h>
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/experiment/graph_runs.h"
#include "core/experiment/paper_protocol.h"
#include "core/graph/graph_file.h"
#include "core/graph/graph_pruning.h"
#include "core/robot/robot_loader.h"
#include "keyframes/io/atomic_file.h"
#include "keyframes/motion_file.h"

namespace sg {
namespace {

struct Options {
  double duration = 3600;
  double every = 60;
  std::string graph;
  bool trace = false;
  bool series = false;
  std::string json;
  double max_growth_kib = 256;
};

struct Sample {
  double sim_s;
  double steps_per_cpu_s;
  long rss_kib;
  long heap_kib;
};

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// A field of /proc/self/status in KiB (VmRSS, VmHWM).
long proc_status_kib(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field + ":", 0) == 0) return std::atol(line.c_str() + field.size() + 1);
  return -1;
}

// Bytes handed out by malloc and not yet freed (small blocks plus mmapped ones).
long heap_in_use_kib() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<long>((m.uordblks + m.hblkhd) / 1024);
}

[[noreturn]] void usage() {
  std::fprintf(stderr,
               "usage: soak_replay [--duration S] [--every S] [--graph G] [--trace] [--series] "
               "[--json OUT] [--max-growth-kib K]\n");
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage();
      return argv[++i];
    };
    if (a == "--duration")
      o.duration = std::atof(value().c_str());
    else if (a == "--every")
      o.every = std::atof(value().c_str());
    else if (a == "--graph")
      o.graph = value();
    else if (a == "--trace")
      o.trace = true;
    else if (a == "--series")
      o.series = true;
    else if (a == "--json")
      o.json = value();
    else if (a == "--max-growth-kib")
      o.max_growth_kib = std::atof(value().c_str());
    else
      usage();
  }
  if (!(o.duration > 0) || !(o.every > 0) || o.every > o.duration) usage();
  return o;
}

// The graph the paper's quick protocol records: 20 executions of the crawl on flat ground.
MotionGraph quick_graph(const RobotModel& robot) {
  const std::string motion_path = std::string(SG_SOURCE_DIR) + "/assets/motions/crawl.json";
  const Motion motion = load_motion(motion_path, robot.joint_limits());
  RecordOptions record;
  record.executions = PaperProtocol::quick_version().record_executions;
  RecordResult r = record_graph(robot, motion, Condition{}, SimConfig{}, record);
  if (!r.ok) {
    std::fprintf(stderr, "recording failed: %s\n", r.error.c_str());
    std::exit(1);
  }
  return prune(*r.graph);
}

int run(const Options& o) {
  const RobotModel robot = load_robot(builtin_robot_path());
  const MotionGraph graph = o.graph.empty() ? quick_graph(robot) : [&] {
    const MotionGraph g = load_graph(o.graph);
    check_compatible(g, robot.joint_names(), robot.fsr_names(), o.graph);
    return prune_unless_pruned(g);
  }();
  std::printf("graph: %zu nodes, %zu edges; replaying %.0f s under rough + noise%s%s\n",
              graph.node_count(), graph.edge_count(), o.duration, o.trace ? ", with trace" : "",
              o.series ? ", with v(t) series" : "");
  std::printf("%10s %14s %10s %10s\n", "sim s", "steps/cpu s", "RSS KiB", "heap KiB");

  // As the paper protocol's first noise run: its own tiles and noise from seed 1001.
  const Condition condition = Condition::parse("rough,noise");
  SimConfig config;
  config.seed = 1001;
  RunOptions run;
  run.duration = o.duration;
  run.keep_velocity_series = o.series;
  ReplayOptions replay;
  replay.noise_seed = config.seed;
  replay.keep_trace = o.trace;

  std::vector<Sample> samples;
  // An observer of the run loop: heap, RSS and speed every o.every simulated seconds.
  struct SoakObserver : RunObserver {
    const Options& o;
    const RunOptions& run;
    std::vector<Sample>& samples;
    double next, cpu_mark;
    long steps_mark = 0;
    SoakObserver(const Options& o, const RunOptions& run, std::vector<Sample>& samples)
        : o(o), run(run), samples(samples), next(o.every), cpu_mark(thread_cpu_seconds()) {}
    bool after_step(const Simulation& sim, long) override {
      const double t = sim.time() - run.settle_time;
      if (t + 1e-9 < next) return true;
      const double cpu = thread_cpu_seconds();
      const long steps = sim.step_count();
      samples.push_back({t, static_cast<double>(steps - steps_mark) / (cpu - cpu_mark),
                         proc_status_kib("VmRSS"), heap_in_use_kib()});
      const Sample& s = samples.back();
      std::printf("%10.0f %14.0f %10ld %10ld\n", s.sim_s, s.steps_per_cpu_s, s.rss_kib, s.heap_kib);
      std::fflush(stdout);
      cpu_mark = cpu;
      steps_mark = steps;
      next += o.every;
      return true;
    }
  } soak(o, run, samples);
  run.observers.push_back(&soak);
  const ReplayResult r = replay_graph(robot, graph, condition, config, run, replay);
  if (samples.size() < 2) {
    std::fprintf(stderr, "too few samples (the run ended at %.1f s: %s)\n", r.run.duration_s,
                 r.run.error.c_str());
    return 1;
  }
  const Sample& first = samples.front();
  const Sample& last = samples.back();
  const long growth = last.heap_kib - first.heap_kib;
  const long peak = proc_status_kib("VmHWM");
  std::printf("\nrun: %s\n", r.run.summary().c_str());
  std::printf("new states (trace): %ld\n", r.run.graph.new_states);
  std::printf(
      "peak RSS %ld KiB; heap after the first interval %ld KiB, at the end %ld KiB "
      "(growth %ld KiB)\n",
      peak, first.heap_kib, last.heap_kib, growth);
  std::printf("speed: first interval %.0f, last interval %.0f steps per CPU second (%.0f %%)\n",
              first.steps_per_cpu_s, last.steps_per_cpu_s,
              100.0 * last.steps_per_cpu_s / first.steps_per_cpu_s);
  if (!o.json.empty()) {
    nlohmann::json j;
    j["duration_s"] = o.duration;
    j["trace"] = o.trace;
    j["series"] = o.series;
    j["peak_rss_kib"] = peak;
    j["heap_growth_kib"] = growth;
    j["run"] = r.run.to_json(false);
    for (const Sample& s : samples)
      j["samples"].push_back({{"sim_s", s.sim_s},
                              {"steps_per_cpu_s", s.steps_per_cpu_s},
                              {"rss_kib", s.rss_kib},
                              {"heap_kib", s.heap_kib}});
    write_file_atomically(o.json, j.dump(2) + "\n");
  }
  if (!r.run.ok) {
    std::fprintf(stderr, "the replay ended early: %s\n", r.run.error.c_str());
    return 1;
  }
  if (static_cast<double>(growth) > o.max_growth_kib) {
    std::fprintf(stderr, "the heap grew by %ld KiB after the first interval (limit %.0f)\n", growth,
                 o.max_growth_kib);
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace sg

int main(int argc, char** argv) {
  try {
    return sg::run(sg::parse(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
