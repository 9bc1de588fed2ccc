// sensegraph record: the motion's sensory state-transition graph from open-loop runs (Sec. II-A).
#include <cstdio>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "app/sim_options.h"
#include "core/experiment/graph_runs.h"
#include "core/graph/graph_file.h"
#include "keyframes/io/input_error.h"

namespace sg {

namespace {
const std::vector<OptionSpec> kOptions = {
    sim_option::motion("key-frame motion file (JSON)"),
    {"runs", true, "N",
     "executions to record (the paper: 100); a periodic motion's execution is one period"},
    {"out", true, "GRAPH", "graph file to write (JSON, written atomically)"},
    sim_option::condition(
        "environment while recording (default flat), as for play, e.g. sensor_noise=1 "
        "(real sensors)"),
    sim_option::seed(),
    {"delta", true, "D", "node threshold Delta in normalised units (default 2, the paper's)"},
    sim_option::iterations(),
    sim_option::robot(),
    sim_option::package_path(),
};

const SimOptionRules kRules = {"record", /*graph=*/false, /*duration=*/false,
                               "recording is open-loop without servo noise"};
}  // namespace

int cmd_record(const Arguments& argv) {
  CliArgs args("record", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s",
        format_help("sensegraph record --motion M --runs N [--condition C] [--seed N] --out GRAPH",
                    "Plays the motion open-loop and records the sensory state-transition graph\n"
                    "(paper Sec. II-A); prints and stores its node and edge counts.",
                    kOptions)
            .c_str());
    return 0;
  }
  const std::string out = args.require("out");
  const SimInputs in = parse_sim_options(args, kRules);
  const Motion& motion = *in.motion;
  const Condition& condition = in.condition;
  const SimConfig& config = in.config;
  RecordOptions options;
  options.executions = static_cast<int>(args.get_uint("runs", 100));
  if (options.executions < 1) throw InputError("sensegraph record", 0, "--runs must be at least 1");
  options.Delta = args.get_double("delta", 2.0);
  if (!(options.Delta > 0)) throw InputError("sensegraph record", 0, "--delta must be positive");
  ProgressBar bar("record " + motion.name);
  options.progress = [&bar](double f) { bar.update(f); };
  const RecordResult r = record_graph(in.robot, motion, condition, config, options);
  bar.finish();
  if (!r.ok) {
    std::fprintf(stderr, "sensegraph record: %s (no graph written)\n", r.error.c_str());
    return 1;
  }
  save_graph(*r.graph, out);
  std::printf(
      "recorded %s [%s] seed %llu: %d executions, %.0f s simulated: %zu nodes, %zu edges -> %s\n",
      motion.name.c_str(), condition.to_string().c_str(),
      static_cast<unsigned long long>(config.seed), r.graph->metadata().executions, r.simulated_s,
      r.graph->node_count(), r.graph->edge_count(), out.c_str());
  return 0;
}

}  // namespace sg
