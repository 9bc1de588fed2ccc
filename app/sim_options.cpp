#include "app/sim_options.h"

#include "core/graph/graph_file.h"
#include "core/robot/robot_loader.h"
#include "keyframes/io/input_error.h"
#include "keyframes/motion_file.h"

namespace sg {

namespace sim_option {

OptionSpec robot() {
  return {"robot", true, "URDF", "robot file (default: the built-in humanoid22)"};
}
OptionSpec package_path() {
  return {"package-path", true, "DIR",
          "folder to look for package:// mesh packages in, after the robot file's folders "
          "(repeatable; then ROS_PACKAGE_PATH)",
          true};
}
OptionSpec motion(std::string help) {
  return {"motion", true, "M", std::move(help)};
}
OptionSpec graph() {
  return {"graph", true, "GRAPH", "graph file written by `sensegraph record`"};
}
OptionSpec condition(std::string help) {
  return {"condition", true, "C", std::move(help)};
}
OptionSpec seed(std::string help) {
  return {"seed", true, "N", std::move(help)};
}
OptionSpec duration(std::string help) {
  return {"duration", true, "S", std::move(help)};
}
OptionSpec noise() {
  return {"noise", false, "",
          "servo noise eta(v) on every command (Sec. III-C); same as adding 'noise' to "
          "--condition"};
}

OptionSpec iterations() {
  return {"iterations", true, "N",
          "QuickStep iterations per 1 ms step (default 20, chosen for the built-in robot; a "
          "robot with much lighter links between heavy ones may need more, docs/simulation.md)"};
}

}  // namespace sim_option

RobotModel load_robot_option(const CliArgs& args, const std::string& side_file) {
  return load_robot(args.get("robot", builtin_robot_path()), side_file, args.all("package-path"));
}

SimInputs parse_sim_options(const CliArgs& args, const SimOptionRules& rules) {
  const std::string graph_path = rules.graph ? args.require("graph") : "";
  SimInputs in{load_robot_option(args), {}, {}, {}, {}, {}};
  if (rules.graph) {
    in.graph = load_graph_for_robot(graph_path, in.robot.joint_names(), in.robot.fsr_names());
  } else {
    in.motion = load_motion(args.require("motion"), in.robot.joint_limits());
  }
  in.condition = Condition::parse(args.get("condition", "flat"));
  if (!rules.noise_refusal.empty() && in.condition.servo_noise) {
    throw InputError("--condition", 0, rules.noise_refusal);
  }
  if (rules.noise_refusal.empty() && args.has("noise")) in.condition.servo_noise = true;
  in.config.seed = args.get_uint("seed", 1);
  const std::uint64_t iterations =
      args.get_uint("iterations", static_cast<std::uint64_t>(in.config.iterations));
  if (iterations < 1 || iterations > static_cast<std::uint64_t>(sim_option::kMaxIterations)) {
    throw InputError("--iterations", 0,
                     "must be from 1 to " + std::to_string(sim_option::kMaxIterations) + ", got " +
                         std::to_string(iterations));
  }
  in.config.iterations = static_cast<int>(iterations);
  if (rules.duration) {
    in.duration = args.get_double("duration", kDefaultDuration);
    if (!(in.duration > 0)) {
      throw InputError("sensegraph " + rules.command, 0, "--duration must be positive");
    }
  }
  return in;
}

}  // namespace sg
