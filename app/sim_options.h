// The options every simulating subcommand shares (play, record, replay, snapshot): the robot,
// what drives it (a motion file or a graph file), the condition, the seed and the duration.
// Their specs, help lines and parsing live here once; each command lists the specs it takes,
// in its own order, beside its own options, and reads them all with parse_sim_options.
#pragma once

#include <optional>
#include <string>

#include "app/cli_args.h"
#include "core/graph/motion_graph.h"
#include "core/robot/robot_model.h"
#include "core/sim/condition.h"
#include "core/sim/simulation.h"
#include "keyframes/motion.h"

namespace sg {

// The specs. Where the commands word a help line differently, the command passes its own.
namespace sim_option {
inline constexpr const char* kMotionHelp =
    "key-frame motion file (JSON), e.g. assets/motions/crawl.json";
inline constexpr const char* kConditionHelp =
    "environment: flat, friction=F, mass=M, slope=DEG, rough[:SEED], roughness=S, "
    "sensor_noise=S, push=F@T[:back|left|right], obstacle=H@X, combined with commas";
inline constexpr const char* kSeedHelp = "random seed (default 1)";

OptionSpec robot();
OptionSpec package_path();  // repeatable: where package:// mesh paths are looked for
OptionSpec motion(std::string help = kMotionHelp);
OptionSpec graph();
OptionSpec condition(std::string help = kConditionHelp);
OptionSpec seed(std::string help = kSeedHelp);
OptionSpec duration(std::string help);
OptionSpec noise();
// QuickStep iterations per time step (SimConfig::iterations; docs/simulation.md, "A robot the
// convergence study did not cover").
OptionSpec iterations();
inline constexpr int kMaxIterations = 1000;
}  // namespace sim_option

// How a command uses the options.
struct SimOptionRules {
  std::string command;    // "play": option errors read "sensegraph play: ..."
  bool graph = false;     // false: --motion M drives the robot; true: --graph GRAPH
  bool duration = false;  // --duration S (default 240 s, must be positive)
  // Empty: servo noise is allowed (--condition noise, and --noise when the command lists it).
  // Otherwise 'noise' in --condition is refused with this reason.
  std::string noise_refusal;
};

inline constexpr double kDefaultDuration = 240;  // s, the paper's 4 minutes

struct SimInputs {
  RobotModel robot;
  std::optional<Motion> motion;      // without rules.graph
  std::optional<MotionGraph> graph;  // with rules.graph: a graph recorded on this robot
  Condition condition;
  SimConfig config;  // the seed from --seed, the iterations from --iterations, the rest default
  double duration = kDefaultDuration;
};

// Loads --robot (default: the built-in robot) with the --package-path folders the command has.
RobotModel load_robot_option(const CliArgs& args, const std::string& side_file = "");

// Reads and checks the robot, the motion or graph, the condition, the seed and the duration,
// in that order (a graph's --graph is required before the robot is read, as the commands
// always did). Throws InputError on the first problem, before anything is simulated.
SimInputs parse_sim_options(const CliArgs& args, const SimOptionRules& rules);

}  // namespace sg
