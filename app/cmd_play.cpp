// sensegraph play --motion M: the motion played open-loop (feed-forward) on the simulated robot.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "app/sim_options.h"
#include "core/experiment/open_loop_run.h"
#include "keyframes/io/atomic_file.h"
#include "keyframes/io/input_error.h"

namespace sg {

namespace {
const std::vector<OptionSpec> kOptions = {
    sim_option::motion(),
    sim_option::condition(),
    sim_option::duration("seconds of motion to simulate (default 240, the paper's 4 minutes)"),
    sim_option::seed(
        "random seed: ODE constraint order, rough terrain without its own seed (default 1)"),
    {"tempo", true, "K", "play q(K t): K > 1 faster, K < 1 slower than authored (default 1)"},
    {"json", true, "OUT", "write the result as JSON (written atomically)"},
    {"series", false, "", "include the v(t), COM, torso roll and heading series in the JSON"},
    {"reflex", false, "",
     "the sensory-feedback baseline: the key-frames plus torso attitude reflexes (gains "
     "chosen on seeds 1-5; docs/future_work.md, section 5)"},
    sim_option::iterations(),
    sim_option::robot(),
    sim_option::package_path(),
};

const SimOptionRules kRules = {
    "play", /*graph=*/false, /*duration=*/true,
    "'noise' applies to graph replay and its open-loop baseline (sensegraph paper); play has no "
    "servo noise"};
}  // namespace

int cmd_play(const Arguments& argv) {
  CliArgs args("play", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s",
        format_help(
            "sensegraph play --motion M [--condition C] [--duration S] [--seed N] [--tempo K] "
            "[--reflex] [--json OUT]",
            "Plays a key-frame motion open-loop on the simulated robot and reports its mean\n"
            "velocity v (paper Sec. III, T = 4 s) and the variance of the torso roll. With\n"
            "--reflex, torso roll and pitch reflexes (a torso IMU the graph does not use) correct\n"
            "the key-frames' hip and shoulder targets: the baseline with sensory feedback but no\n"
            "graph.",
            kOptions)
            .c_str());
    return 0;
  }
  const SimInputs in = parse_sim_options(args, kRules);
  const Motion& motion = *in.motion;
  RunOptions options;
  options.duration = in.duration;
  options.keep_trajectory = args.has("series");
  options.tempo = args.get_double("tempo", 1.0);
  if (!(options.tempo > 0.0))
    throw InputError("sensegraph play", 0,
                     "option '--tempo' must be > 0, got '" + args.get("tempo") + "'");
  if (args.has("reflex")) options.reflex = chosen_reflex_gains();
  ProgressBar bar("play " + motion.name);
  options.progress = [&bar](double f) { bar.update(f); };
  const RunResult result = run_open_loop(in.robot, motion, in.condition, in.config, options);
  bar.finish();
  std::printf("%s\n", result.summary().c_str());
  if (args.has("json"))
    write_file_atomically(args.get("json"), result.to_json(args.has("series")).dump(2) + "\n");
  return result.ok ? 0 : 1;
}

}  // namespace sg
