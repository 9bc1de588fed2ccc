// The opening every study command shares (paper, timestep-study, sweep): the robot, the motion
// (by default the crawl next to the robot), the job count and the output folder, read and
// checked before anything runs.
#pragma once

#include <filesystem>
#include <string>

#include "app/cli_args.h"
#include "core/robot/robot_model.h"
#include "keyframes/motion.h"

namespace sg {

namespace study_option {
OptionSpec out(std::string help);
OptionSpec jobs();
OptionSpec motion();
OptionSpec robot();
}  // namespace study_option

struct StudyInputs {
  RobotModel robot;
  Motion motion;
  std::string robot_path, motion_path;  // absolute: what jobs on other machines read
  int jobs = 1;
  std::filesystem::path out;
};

// --robot (default: the built-in humanoid22), --motion when the command has it (default:
// motions/crawl.json next to the robot's folder), --jobs (default: every hardware thread, at
// least 1) and --out (required). Throws InputError, with `command` ("sensegraph paper") for
// option errors.
StudyInputs parse_study_options(const CliArgs& args, const std::string& command);

// Creates the output folder, once every option has been checked (a bad command line leaves
// nothing behind); InputError when it cannot be created.
void create_output_folder(const std::filesystem::path& out);

}  // namespace sg
