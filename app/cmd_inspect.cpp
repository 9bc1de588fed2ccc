// sensegraph inspect --robot URDF: what the loader made of a robot file.
#include <cmath>
#include <cstdio>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/sim_options.h"
#include "core/robot/robot_loader.h"

namespace sg {

namespace {
const std::vector<OptionSpec> kOptions = {
    sim_option::robot(),
    sim_option::package_path(),
    {"side", true, "JSON", "side file with servo and sensor parameters (default: URDF with .json)"},
};
constexpr double kDeg = 180.0 / M_PI;
}  // namespace

int cmd_inspect(const Arguments& argv) {
  CliArgs args("inspect", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s", format_help("sensegraph inspect [--robot URDF] [--package-path DIR]... [--side JSON]",
                          "Prints the joints, limits, masses and touch sensors of a robot file.",
                          kOptions)
                  .c_str());
    return 0;
  }
  const RobotModel robot = load_robot_option(args, args.get("side"));
  std::printf("robot '%s' (%s)\n", robot.name.c_str(), robot.source_file.c_str());
  std::printf("  %zu links, %zu actuated joints, %d touch sensors (FSR), total mass %.3f kg\n\n",
              robot.links.size(), robot.joints.size(), robot.fsr_count(), robot.total_mass());
  std::printf("joints (degrees; servo kp N m/rad, torque N m, speed rad/s):\n");
  std::printf("  %-3s %-18s %-16s %-16s %9s %9s %6s %7s %6s\n", "#", "name", "parent", "child",
              "lower", "upper", "kp", "torque", "speed");
  for (size_t i = 0; i < robot.joints.size(); ++i) {
    const RobotJoint& j = robot.joints[i];
    char lo[32] = "-", hi[32] = "-";
    if (j.limited) {
      std::snprintf(lo, sizeof lo, "%.1f", j.lower * kDeg);
      std::snprintf(hi, sizeof hi, "%.1f", j.upper * kDeg);
    }
    std::printf("  %-3zu %-18s %-16s %-16s %9s %9s %6.1f %7.2f %6.2f\n", i, j.name.c_str(),
                robot.links[j.parent_link].name.c_str(), robot.links[j.child_link].name.c_str(), lo,
                hi, j.servo.kp, j.servo.max_torque, j.servo.max_speed);
  }
  std::printf("\nlinks (kg; touch sensors = collision shapes):\n");
  for (const RobotLink& l : robot.links) {
    std::printf("  %-18s %6.3f kg ", l.name.c_str(), l.mass);
    for (const CollisionShape& s : l.shapes) {
      const char* kind = s.kind == CollisionShape::Kind::Box      ? "box"
                         : s.kind == CollisionShape::Kind::Sphere ? "sphere"
                         : s.kind == CollisionShape::Kind::Mesh   ? "mesh"
                                                                  : "cylinder";
      if (s.kind == CollisionShape::Kind::Mesh && s.mesh) {
        std::printf(" [%s mesh %zu triangles]", s.name.c_str(), s.mesh->triangles.size());
      } else {
        std::printf(" [%s %s]", s.name.c_str(), kind);
      }
    }
    std::printf("\n");
  }
  std::printf("\nservo and sensor parameters: %s\n",
              robot.side_file.empty() ? "defaults (no side file; see the warning below)"
                                      : ("side file " + robot.side_file).c_str());
  std::printf("sensors: encoder sigma %.4f rad (%.2f deg), FSR sigma %.3f N, noise %s\n",
              robot.sensors.encoder_sigma, robot.sensors.encoder_sigma * kDeg,
              robot.sensors.fsr_sigma, robot.sensors.noise_enabled ? "on" : "off");
  for (const std::string& w : robot.warnings) std::printf("warning: %s\n", w.c_str());
  return 0;
}

}  // namespace sg
