#include "app/study_options.h"

#include "core/experiment/parallel_runs.h"
#include "core/robot/robot_loader.h"
#include "keyframes/io/input_error.h"
#include "keyframes/motion_file.h"

namespace sg {

namespace study_option {
OptionSpec out(std::string help) {
  return {"out", true, "DIR", std::move(help)};
}
OptionSpec jobs() {
  return {"jobs", true, "N",
          "runs in parallel (default: all hardware threads); results do not depend on it"};
}
OptionSpec motion() {
  return {"motion", true, "M", "motion (default: assets/motions/crawl.json next to the robot)"};
}
OptionSpec robot() {
  return {"robot", true, "URDF", "robot file (default: the built-in humanoid22)"};
}
}  // namespace study_option

StudyInputs parse_study_options(const CliArgs& args, const std::string& command) {
  const std::filesystem::path out = args.require("out");
  const std::string robot_path = args.get("robot", builtin_robot_path());
  RobotModel robot = load_robot(robot_path);
  const std::string motion_path = args.get(
      "motion",
      (std::filesystem::path(robot_path).parent_path().parent_path() / "motions/crawl.json")
          .string());
  Motion motion = load_motion(motion_path, robot.joint_limits());
  const int jobs =
      static_cast<int>(args.get_uint("jobs", static_cast<std::uint64_t>(available_threads())));
  if (jobs < 1) throw InputError(command, 0, "--jobs must be at least 1");
  return {std::move(robot),
          std::move(motion),
          std::filesystem::absolute(robot_path).lexically_normal().string(),
          std::filesystem::absolute(motion_path).lexically_normal().string(),
          jobs,
          out};
}

void create_output_folder(const std::filesystem::path& out) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw InputError(out.string(), 0, "cannot create the output folder: " + ec.message());
}

}  // namespace sg
