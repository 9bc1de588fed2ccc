// sensegraph play --motion M: the motion played open-loop (feed-forward) on the simulated robot.
#include <cstdio>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "core/experiment/open_loop_run.h"
#include "core/robot/robot_loader.h"
#include "keyframes/io/atomic_file.h"
#include "keyframes/io/input_error.h"
#include "keyframes/motion_file.h"

namespace sg {

namespace {
const std::vector<OptionSpec> kOptions = {
    {"motion", true, "M", "key-frame motion file (JSON), e.g. assets/motions/crawl.json"},
    {"condition", true, "C",
     "environment: flat, friction=F, mass=M, slope=DEG, rough[:SEED], combined with commas"},
    {"duration", true, "S", "seconds of motion to simulate (default 240, the paper's 4 minutes)"},
    {"seed", true, "N",
     "random seed: ODE constraint order, rough terrain without its own seed (default 1)"},
    {"json", true, "OUT", "write the result as JSON (written atomically)"},
    {"series", false, "", "include the v(t) and COM series in the JSON"},
    {"robot", true, "URDF", "robot file (default: the built-in humanoid22)"},
};
}  // namespace

int cmd_play(const Arguments& argv) {
  CliArgs args("play", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s",
        format_help(
            "sensegraph play --motion M [--condition C] [--duration S] [--seed N] [--json OUT]",
            "Plays a key-frame motion open-loop on the simulated robot and reports its mean\n"
            "velocity v (paper Sec. III, T = 4 s) and the variance of the torso roll.",
            kOptions)
            .c_str());
    return 0;
  }
  const RobotModel robot = load_robot(args.get("robot", builtin_robot_path()));
  const Motion motion = load_motion(args.require("motion"), robot.joint_limits());
  const Condition condition = Condition::parse(args.get("condition", "flat"));
  if (condition.servo_noise)
    throw InputError(
        "--condition", 0,
        "'noise' applies to graph replay and its open-loop baseline (sensegraph paper); "
        "play has no servo noise");
  SimConfig config;
  config.seed = args.get_uint("seed", 1);
  RunOptions options;
  options.duration = args.get_double("duration", 240);
  if (!(options.duration > 0))
    throw InputError("sensegraph play", 0, "--duration must be positive");
  options.keep_trajectory = args.has("series");
  ProgressBar bar("play " + motion.name);
  options.progress = [&bar](double f) { bar.update(f); };
  const RunResult result = run_open_loop(robot, motion, condition, config, options);
  bar.finish();
  std::printf("%s\n", result.summary().c_str());
  if (args.has("json"))
    write_file_atomically(args.get("json"), result.to_json(args.has("series")).dump(2) + "\n");
  return result.ok ? 0 : 1;
}

}  // namespace sg
