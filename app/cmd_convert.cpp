// sensegraph convert IN OUT: a motion from one file format to another (JSON, Webots .motion,
// CSV of q(t)), each chosen by its file's extension.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/sim_options.h"
#include "core/robot/robot_loader.h"
#include "keyframes/io/atomic_file.h"
#include "keyframes/io/input_error.h"
#include "keyframes/io/number_text.h"
#include "keyframes/motion_interchange.h"
#include "keyframes/unkeyed_joints.h"

namespace sg {

namespace {
const std::vector<OptionSpec> kOptions = {
    sim_option::robot(),
    sim_option::package_path(),
    {"rate", true, "HZ", "samples per second when writing a .csv (default 100)"},
    {"tolerance", true, "DEG",
     "when reading a .csv: the largest deviation of the kept keys from a sample (default 0.5)"},
};

const char* const kCommand = "sensegraph convert";

MotionFormat format_of(const std::string& path) {
  if (const auto format = motion_format_for_path(path)) return *format;
  throw InputError(path, 0, "unknown motion file extension; expected .json, .motion or .csv");
}

InterchangeOptions read_options(const CliArgs& args) {
  InterchangeOptions options;
  options.rate_hz = args.get_double("rate", options.rate_hz);
  if (!(options.rate_hz > 0) || !std::isfinite(options.rate_hz))
    throw InputError(kCommand, 0, "option '--rate' must be > 0, got '" + args.get("rate") + "'");
  options.tolerance_deg = args.get_double("tolerance", options.tolerance_deg);
  if (!(options.tolerance_deg >= 0) || !std::isfinite(options.tolerance_deg)) {
    throw InputError(kCommand, 0,
                     "option '--tolerance' must be >= 0, got '" + args.get("tolerance") + "'");
  }
  return options;
}

std::string count_text(std::size_t n, const char* what) {
  std::string text = std::to_string(n);
  text += ' ';
  text += what;
  if (n != 1) text += 's';
  return text;
}
}  // namespace

int cmd_convert(const Arguments& argv) {
  CliArgs args("convert", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s",
        format_help(
            "sensegraph convert IN OUT [--robot URDF] [--rate HZ] [--tolerance DEG]",
            "Converts a motion between sensegraph's JSON (.json), Webots motions (.motion) and\n"
            "tables of q(t) in degrees (.csv), each format chosen by the file's extension.\n"
            "A .csv read is decimated to linear keys within --tolerance; one written is sampled\n"
            "at --rate from 0 to the motion's duration. The output is written atomically and\n"
            "only if the whole conversion succeeds.",
            kOptions)
            .c_str());
    return 0;
  }
  if (args.positional().size() != 2) {
    throw InputError(kCommand, 0,
                     "expected IN and OUT files, got " + std::to_string(args.positional().size()) +
                         " arguments");
  }
  const std::string& in_path = args.positional()[0];
  const std::string& out_path = args.positional()[1];
  const MotionFormat in_format = format_of(in_path);
  const MotionFormat out_format = format_of(out_path);
  const InterchangeOptions options = read_options(args);
  const RobotModel robot = load_robot_option(args);

  const ImportedMotion in = load_any_motion(in_path, robot.joint_limits(), options);
  std::string text;
  try {
    text = motion_text(in.motion, out_format, options);
  } catch (const std::invalid_argument& e) {
    std::string reason = "cannot be written as ";
    reason += motion_format_name(out_format);
    reason += ": ";
    reason += e.what();
    throw InputError(in_path, 0, reason);
  }
  write_file_atomically(out_path, text);

  if (!in.unkeyed_joints.empty()) {
    std::fprintf(stderr,
                 "warning: %s: nothing sets %s; the first key holds them at the robot's zero "
                 "(clamped into their limits)\n",
                 in_path.c_str(), unkeyed_joints_text(in.unkeyed_joints).c_str());
  }
  std::printf("%s (%s, %s) -> %s (%s)\n", in_path.c_str(), motion_format_name(in_format),
              count_text(in.motion.keys.size(), "key").c_str(), out_path.c_str(),
              motion_format_name(out_format));
  if (in_format == MotionFormat::Csv) {
    std::printf("kept %zu of %zu samples as keys, max error %s deg (tolerance %s deg)\n",
                in.motion.keys.size(), in.samples, rounded_text(in.max_error_deg, 4).c_str(),
                shortest_text(options.tolerance_deg).c_str());
  }
  return 0;
}

}  // namespace sg
