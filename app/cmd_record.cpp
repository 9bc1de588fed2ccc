// sensegraph record: the motion's sensory state-transition graph from open-loop runs (Sec. II-A).
#include <cstdio>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "core/graph/graph_file.h"
#include "core/experiment/graph_runs.h"
#include "core/robot/robot_loader.h"
#include "keyframes/io/input_error.h"
#include "keyframes/motion_file.h"

namespace sg {

namespace {
const std::vector<OptionSpec> kOptions = {
    {"motion", true, "M", "key-frame motion file (JSON)"},
    {"runs", true, "N",
     "executions to record (the paper: 100); a periodic motion's execution is one period"},
    {"out", true, "GRAPH", "graph file to write (JSON, written atomically)"},
    {"condition", true, "C", "environment while recording (default flat)"},
    {"seed", true, "N", "random seed (default 1)"},
    {"delta", true, "D", "node threshold Delta in normalised units (default 2, the paper's)"},
    {"robot", true, "URDF", "robot file (default: the built-in humanoid22)"},
};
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
  const RobotModel robot = load_robot(args.get("robot", builtin_robot_path()));
  const Motion motion = load_motion(args.require("motion"), robot.joint_limits());
  const Condition condition = Condition::parse(args.get("condition", "flat"));
  if (condition.servo_noise)
    throw InputError("--condition", 0, "recording is open-loop without servo noise");
  RecordOptions options;
  options.executions = static_cast<int>(args.get_uint("runs", 100));
  if (options.executions < 1) throw InputError("sensegraph record", 0, "--runs must be at least 1");
  options.Delta = args.get_double("delta", 2.0);
  if (!(options.Delta > 0)) throw InputError("sensegraph record", 0, "--delta must be positive");
  SimConfig config;
  config.seed = args.get_uint("seed", 1);
  ProgressBar bar("record " + motion.name);
  options.progress = [&bar](double f) { bar.update(f); };
  const RecordResult r = record_graph(robot, motion, condition, config, options);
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
